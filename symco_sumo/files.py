"""Every file the tool writes goes through here: written whole or not at all.

:func:`atomic_write` writes into a temporary file beside the target, flushes and fsyncs
it, renames it over the target (``os.replace`` is atomic on POSIX and Windows) and
fsyncs the directory, so a crash or ``kill -9`` at any instant leaves either the old
file or the new one — never a truncated one. Files get the usual ``0644`` mode (less the
umask), not ``mkstemp``'s ``0600``.

Example:
    >>> import tempfile, pathlib
    >>> d = pathlib.Path(tempfile.mkdtemp())
    >>> write_json(d / "state.json", {"episode": 3})
    PosixPath('...state.json')
    >>> read_json(d / "state.json")
    {'episode': 3}
"""

from __future__ import annotations

import contextlib
import errno
import json
import os
import tempfile
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import IO, Any

from symco_sumo.errors import ConfigError

_MODE = 0o644


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _fsync_dir(path: Path) -> None:
    try:
        fd = os.open(path, os.O_RDONLY)
    except OSError:  # e.g. Windows: directories cannot be opened
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


@contextlib.contextmanager
def atomic_open(path: str | os.PathLike[str], mode: str = "w") -> Iterator[IO]:
    """Open a temporary file that replaces ``path`` when the block ends without error.

    ``mode`` is ``"w"`` (text) or ``"wb"`` (binary). On an exception the temporary file
    is removed and ``path`` is left as it was.
    """
    if mode not in ("w", "wb"):
        raise ValueError(f"mode must be 'w' or 'wb', actual value: {mode!r}")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with (
            os.fdopen(fd, mode)
            if "b" in mode
            else os.fdopen(fd, mode, encoding="utf-8", newline="")
        ) as f:
            yield f
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, _MODE & ~_umask())
        os.replace(tmp, path)
    except OSError as exc:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        if exc.filename:
            raise
        raise OSError(
            exc.errno, f"cannot write the file ({exc.strerror or exc})", str(path)
        ) from None
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise
    _fsync_dir(path.parent)


def atomic_write(
    path: str | os.PathLike[str], write: Callable[[IO], Any], binary: bool = False
) -> Path:
    """``write(f)`` into a temporary file that then replaces ``path`` atomically."""
    with atomic_open(path, "wb" if binary else "w") as f:
        write(f)
    return Path(path)


def write_text(path: str | os.PathLike[str], text: str) -> Path:
    """Replace ``path`` with ``text`` atomically."""
    return atomic_write(path, lambda f: f.write(text))


def write_json(path: str | os.PathLike[str], data: Any, indent: int | None = 2) -> Path:
    """Replace ``path`` with ``data`` as JSON atomically (non-JSON values as ``str``)."""
    return write_text(path, json.dumps(data, indent=indent, default=str))


def write_csv(path: str | os.PathLike[str], frame, **to_csv: Any) -> Path:
    """Replace ``path`` with a pandas DataFrame as CSV (no index) atomically."""
    to_csv.setdefault("index", False)
    return atomic_write(path, lambda f: frame.to_csv(f, **to_csv))


def write_torch(path: str | os.PathLike[str], obj: Any) -> Path:
    """Replace ``path`` with ``torch.save(obj)`` atomically. A write that fails (a full
    disk, a file-size limit) is an OSError naming the file, ``path`` left as it was:
    torch reports it as a RuntimeError of its zip writer."""
    import torch

    try:
        return atomic_write(path, lambda f: torch.save(obj, f), binary=True)
    except (OSError, RuntimeError) as exc:
        text = str(exc)
        # torch's zip writer says "PytorchStreamWriter failed writing file", "unexpected pos"
        torch_write = any(k in text for k in ("inline_container", "StreamWriter", "unexpected pos"))
        if isinstance(exc, RuntimeError) and not torch_write:
            raise  # not a write failure: not ours to rename
        why = exc.strerror if isinstance(exc, OSError) and exc.strerror else "the write failed"
        raise OSError(
            errno.EIO,
            f"cannot write the file ({why}: a full disk or a file-size limit?); the previous one is kept",
            str(path),
        ) from None


def append_csv_row(path: str | os.PathLike[str], row: dict) -> None:
    """Append one row to a CSV log (with the header when the file is new or empty).

    The line (and the header) goes out in one ``write`` with ``O_APPEND``, so a crash or
    ``kill -9`` leaves it whole or absent; only a power loss may cut the last line short,
    and :func:`read_csv_log` drops such a line. The file is not fsync'd per row: a log is
    rewritten whole (:func:`write_csv`) whenever a run resumes.
    """
    import pandas as pd

    fd = os.open(path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, _MODE)
    try:
        header = os.fstat(fd).st_size == 0
        os.write(fd, pd.DataFrame([row]).to_csv(header=header, index=False).encode("utf-8"))
    finally:
        os.close(fd)


def read_csv_log(path: str | os.PathLike[str], what: str = "CSV log"):
    """A CSV log as a DataFrame, without a last line cut short (one not ended by a
    newline). An empty file is an empty DataFrame; a missing, binary or malformed file
    raises :class:`ConfigError` naming it."""
    import io

    import pandas as pd

    path = Path(path)
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise ConfigError(f"{path}: {what} not found") from None
    except (IsADirectoryError, PermissionError) as exc:
        raise ConfigError(f"{path}: not a readable {what} ({type(exc).__name__})") from None
    if not data.endswith(b"\n"):
        data = data[: data.rfind(b"\n") + 1]
    if not data.strip():
        return pd.DataFrame()
    try:
        # floats must read back exactly (a resume rewrites the log): pandas 3 does by default
        exact = {} if int(pd.__version__.split(".")[0]) >= 3 else {"float_precision": "round_trip"}
        return pd.read_csv(io.BytesIO(data), encoding="utf-8", **exact)
    except (pd.errors.ParserError, UnicodeDecodeError) as exc:
        raise ConfigError(f"{path}: not a readable {what} ({type(exc).__name__})") from None


def read_json(path: str | os.PathLike[str], what: str = "JSON file") -> Any:
    """Parse ``path`` as JSON; a missing, empty, binary or corrupt file raises
    :class:`ConfigError` naming it."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ConfigError(f"{path}: {what} not found") from None
    except (UnicodeDecodeError, IsADirectoryError, PermissionError) as exc:
        raise ConfigError(f"{path}: not a readable {what} ({type(exc).__name__})") from None
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise ConfigError(f"{path}: not a valid {what} ({exc.msg} at line {exc.lineno})") from None


def shown_path(path: str | os.PathLike[str]) -> str:
    """``path`` as a written report names it, never as an absolute path of this machine.

    A relative path stays as given. An absolute one becomes: ``networks/...`` for a shipped
    network (in a checkout or in an installed wheel alike), relative to the repository
    checkout or to the current directory when it lies under one of them, else its file
    name alone.

    Example:
        >>> from symco_sumo.resources import data_dirs
        >>> shown_path(data_dirs().networks / "merge_paper" / "merge_paper.net.xml")
        'networks/merge_paper/merge_paper.net.xml'
        >>> shown_path("/nowhere/else/x.net.xml")
        'x.net.xml'
    """
    from symco_sumo.resources import CHECKOUT_DIR, data_dirs

    path = Path(path)
    if not path.is_absolute():
        return path.as_posix()
    path = path.resolve()
    bases = [(data_dirs().networks.resolve(), Path("networks"))]
    if (CHECKOUT_DIR / "pyproject.toml").is_file():  # a checkout, not site-packages
        bases.append((CHECKOUT_DIR.resolve(), Path()))
    bases.append((Path.cwd().resolve(), Path()))
    for base, prefix in bases:
        if path.is_relative_to(base):
            return (prefix / path.relative_to(base)).as_posix()
    return path.name


def git_commit(path: str | os.PathLike[str] | None = None) -> str:
    """The short git commit of the checkout holding ``path`` (default: this package),
    ``-dirty`` appended when tracked files differ from it; ``"unknown"`` outside git."""
    import subprocess

    cwd = Path(path) if path is not None else Path(__file__).resolve().parent
    try:
        head = subprocess.run(
            ["git", "rev-parse", "--short", "HEAD"],
            cwd=cwd,
            capture_output=True,
            text=True,
            timeout=10,
        )
        if head.returncode != 0 or not head.stdout.strip():
            return "unknown"
        dirty = (
            subprocess.run(
                ["git", "diff", "--quiet", "HEAD", "--", "."],
                cwd=cwd,
                capture_output=True,
                timeout=10,
            ).returncode
            == 1
        )
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return head.stdout.strip() + ("-dirty" if dirty else "")


LOCK_FILE = ".symco.lock"  # in a folder a command writes: who holds it


@contextlib.contextmanager
def locked_dir(path: str | os.PathLike[str], command: str) -> Iterator[Path]:
    """Hold ``path`` (a run or output folder) for this process while the block runs: a
    second command into the same folder at the same time is a ConfigError naming the
    holder, instead of two writers interleaving one log. The lock is ``fcntl.flock`` on
    ``path/.symco.lock``, so the kernel releases it with the process, even after ``kill
    -9``; the file stays (it holds the last holder's pid and command, for the message)."""
    import fcntl

    path = Path(path)
    path.mkdir(parents=True, exist_ok=True)
    lock = path / LOCK_FILE
    fd = os.open(lock, os.O_RDWR | os.O_CREAT, 0o644)
    try:
        _flock_or_say_who(fd, fcntl.LOCK_EX, path)
        os.ftruncate(fd, 0)
        os.write(fd, f"pid {os.getpid()} ({command})".encode())
        yield path
    finally:
        os.close(fd)  # releases the lock


def _flock_or_say_who(fd: int, mode: int, path) -> None:
    """``flock(fd, mode)`` without waiting; held by another process: a ConfigError naming
    the holder the lock file records."""
    import fcntl

    try:
        fcntl.flock(fd, mode | fcntl.LOCK_NB)
    except BlockingIOError:
        holder = os.read(fd, 200).decode("utf-8", "replace").strip() or "another process"
        raise ConfigError(
            f"{path}: in use by {holder}; wait for it to end or choose another folder"
        ) from None


def ensure_unlocked(path: str | os.PathLike[str]) -> None:
    """Raise the :func:`locked_dir` error if another process holds ``path`` now (checked
    before anything else is said about the folder); creates nothing."""
    import fcntl

    lock = Path(path) / LOCK_FILE
    try:
        fd = os.open(lock, os.O_RDONLY)
    except OSError:
        return  # no lock file: nobody has held the folder
    try:
        _flock_or_say_who(fd, fcntl.LOCK_SH, path)
    finally:
        os.close(fd)


def remove_stale_temporaries(path: str | os.PathLike[str]) -> list[Path]:
    """Remove the temporary files (``.NAME.*.tmp``) that an atomic write killed mid-way
    left in ``path`` and its subfolders; call it holding :func:`locked_dir`, when no
    writer of this folder can be alive. Returns what was removed."""
    removed = []
    for tmp in Path(path).rglob(".*.tmp"):
        with contextlib.suppress(FileNotFoundError):
            tmp.unlink()
            removed.append(tmp)
    return removed
