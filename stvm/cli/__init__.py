"""The ``stvm`` command line: one module per subcommand, each a thin layer over the library.

Exit codes name categories: 0 success, 1 the user's ST has problems (or the PLC faulted),
2 usage or I/O error, 3 internal error.

Each subcommand module defines ``register(subparsers)``, which adds its parser and sets
``func`` to a callable ``(args) -> int``. Subcommand modules import heavy libraries (numpy,
pymodbus, matplotlib) inside their functions, never at module level, so ``stvm check`` starts fast.
"""

from __future__ import annotations

import argparse
import importlib
import sys

EXIT_OK = 0
EXIT_USER_ERROR = 1
EXIT_USAGE = 2
EXIT_INTERNAL = 3

# Listed explicitly and in help order; a module that is not written yet is simply not listed.
SUBCOMMANDS: list[str] = ["check", "fmt", "run", "sim", "serve", "hmi", "chart"]


def build_parser() -> argparse.ArgumentParser:
    from stvm import __version__

    parser = argparse.ArgumentParser(
        prog="stvm", description="IEC 61131-3 Structured Text toolchain and soft PLC")
    parser.add_argument("--version", action="version", version=f"stvm {__version__}")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in SUBCOMMANDS:
        importlib.import_module(f"stvm.cli.{name}").register(subparsers)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # argparse exits 2 on usage errors, 0 on --help
        return int(exc.code or 0)
    if not getattr(args, "func", None):
        parser.print_help(sys.stderr)
        return EXIT_USAGE
    try:
        return int(args.func(args))
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:
        return EXIT_OK
    except Exception as exc:  # noqa: BLE001 - the last line of defence: never a raw traceback
        import traceback

        print(f"stvm: internal error: {type(exc).__name__}: {exc}", file=sys.stderr)
        print("please report this with the input that caused it; details follow:", file=sys.stderr)
        traceback.print_exc(limit=8, file=sys.stderr)
        return EXIT_INTERNAL


if __name__ == "__main__":
    sys.exit(main())
