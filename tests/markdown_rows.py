"""Read the Markdown tables a command wrote (pipe tables, as symco_sumo.markdown writes
them), so tests assert cells by column name instead of matching padded lines."""

from __future__ import annotations


def _cells(line: str) -> list[str]:
    return [c.strip() for c in line.strip().strip("|").split("|")]


def md_tables(text: str) -> list[list[dict[str, str]]]:
    """Every table in ``text``, in order: a list of rows, each a dict header -> cell."""
    tables: list[list[dict[str, str]]] = []
    block: list[str] = []
    for line in [*text.splitlines(), ""]:
        if line.lstrip().startswith("|"):
            block.append(line)
            continue
        if len(block) >= 2 and set(block[1].replace("|", "").strip()) <= set(":- "):
            head = _cells(block[0])
            tables.append([dict(zip(head, _cells(row), strict=False)) for row in block[2:]])
        block = []
    return tables


def md_rows(text: str) -> list[dict[str, str]]:
    """The rows of every table in ``text``, one after another."""
    return [row for table in md_tables(text) for row in table]
