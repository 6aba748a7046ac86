"""The ``symco`` command: one module per subcommand, each a thin shell over the package
(``python -m symco_sumo`` is the same command; ``symco --version`` names the release).

Errors a user can fix (a bad value, a missing or unreadable file, a path that cannot be
written) print one line naming the file or field and exit with status 2, without a
traceback. SIGTERM is handled like Ctrl-C (SIGINT): training stops with a checkpoint;
other commands discard their partial results and remove their scratch files.
"""

from __future__ import annotations

import argparse
import os
import signal
import sys
import warnings

from symco_sumo.errors import SymcoError

EXIT_USAGE = 2
EXIT_INTERRUPTED = 130


def version() -> str:
    """``symco-sumo <version>``: the installed distribution's version (importlib.metadata),
    else the package's own ``__version__`` (a checkout that was never installed)."""
    from importlib.metadata import PackageNotFoundError
    from importlib.metadata import version as installed

    try:
        number = installed("symco-sumo")
    except PackageNotFoundError:
        from symco_sumo import __version__ as number
    return f"symco-sumo {number}"


class OneLineParser(argparse.ArgumentParser):
    """A usage error is one line naming the command, the problem and where help is (not
    argparse's usage block), with exit status 2; ``--help`` is argparse's page."""

    def error(self, message: str):
        self.exit(EXIT_USAGE, f"{self.prog}: error: {message} (see `{self.prog} --help`)\n")


def build_parser() -> argparse.ArgumentParser:
    from symco_sumo.commands import (
        benchmark,
        ensemble,
        evaluate,
        experiment,
        export,
        generate,
        import_net,
        inspect,
        render,
        scenarios,
        select,
        simulate,
        train,
    )

    parser = OneLineParser(
        prog="symco",
        description="SymCoDrive on SUMO: altruistic AVs merging a mission vehicle into mixed traffic.",
    )
    parser.add_argument(
        "--version",
        action="version",
        version=version(),
        help="print symco-sumo and its version, and exit",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    for module in (
        scenarios,
        import_net,
        inspect,
        generate,
        simulate,
        render,
        train,
        evaluate,
        select,
        ensemble,
        export,
        experiment,
        benchmark,
    ):
        module.register(sub)
    return parser


def _sigterm_as_interrupt(signum, frame):
    raise KeyboardInterrupt


def _unraisable(hook):
    """``sys.unraisablehook`` that does not lose a stop: a signal handler's KeyboardInterrupt
    raised inside a callback Python cannot raise from (a weakref callback, ``__del__``)
    would be printed and dropped, and the command would go on. It is delivered again to
    the main thread instead, from a helper thread a moment later: delivered from inside
    this hook, the main thread took it at once, in the hook, where it was dropped again
    (measured: 1 of 10 SIGTERMs at a random moment of `symco render`). Anything else goes
    to ``hook``."""
    import _thread
    import threading

    def unraisable(info):
        if info.exc_type is KeyboardInterrupt:
            # a KeyboardInterrupt at the main thread's next step, once it has left the hook;
            # through SIGTERM's handler when it is Python's (the CLI's): a job started in the
            # background by a shell ignores SIGINT, and interrupt_main() then does nothing
            signum = signal.SIGTERM if callable(signal.getsignal(signal.SIGTERM)) else signal.SIGINT
            threading.Timer(0.02, _thread.interrupt_main, args=(signum,)).start()
            return
        hook(info)

    return unraisable


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)

    def one_line_warning(message, category, filename, lineno, file=None, line=None):
        print(f"symco {args.command}: warning: {message}", file=sys.stderr)

    warnings.showwarning = one_line_warning
    old = signal.signal(signal.SIGTERM, _sigterm_as_interrupt)
    old_hook, sys.unraisablehook = sys.unraisablehook, _unraisable(sys.unraisablehook)
    try:
        return int(args.func(args) or 0)
    except SymcoError as exc:
        print(f"symco {args.command}: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        print(f"symco {args.command}: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except BrokenPipeError:  # e.g. `symco simulate | head`: the reader left, not an error of ours
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
    except OSError as exc:  # a path that cannot be read or written: the user's to fix
        where = f"{exc.filename}: " if exc.filename else ""
        print(f"symco {args.command}: error: {where}{exc.strerror or exc}", file=sys.stderr)
        return EXIT_USAGE
    finally:
        signal.signal(signal.SIGTERM, old)
        sys.unraisablehook = old_hook
