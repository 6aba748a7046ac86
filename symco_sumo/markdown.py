"""Markdown tables: the one writer every summary, report and results table goes through.

pandas' ``DataFrame.to_markdown`` (tabulate's ``pipe`` format), with the cells written as
given: numbers are formatted by the caller (``disable_numparse``), so a table says
``0.0 [0.0, 1.9]`` or ``1.50`` exactly as its CSV does.

Example:
    >>> print(table([{"policy": "idle", "merge failed %": "100.0"}]))
    | policy   | merge failed %   |
    |:---------|:-----------------|
    | idle     | 100.0            |
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import Any

import pandas as pd


def table(
    rows: pd.DataFrame | Iterable[dict[str, Any]], columns: Sequence[str] | None = None
) -> str:
    """A Markdown table of ``rows`` (a DataFrame or dicts), in ``columns`` order when given
    (a missing cell is empty); the index is not written."""
    df = rows if isinstance(rows, pd.DataFrame) else pd.DataFrame(list(rows))
    if columns is not None:
        df = df.reindex(columns=list(columns))
    df = df.astype(object).where(df.notna(), "")
    return df.to_markdown(index=False, disable_numparse=True)
