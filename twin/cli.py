"""The `twin` command line: show | perceive | plan | run | bench | experiences | calibrate.

Errors a user can act on (``TwinError``) print as one line on stderr and exit 2;
anything unexpected prints one line too (set TWIN_DEBUG=1 for the traceback).
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys

from twin import __version__
from twin.commands import COMMANDS
from twin.errors import TwinError
from twin.input_limits import one_line


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="twin",
        description="Drake digital twin of a UR5e cell that rearranges objects from language.",
    )
    parser.add_argument("--version", action="version", version=f"twin {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMANDS:
        importlib.import_module(f"twin.commands.{name}").register(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Entry point of the `twin` console script."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        return int(args.func(args) or 0)
    except TwinError as e:
        print(one_line(f"twin {args.command}: {e}"), file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"twin {args.command}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        # The reader went away (`twin plan ... | head`): nothing to say, and nobody to say it to.
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 141
    except Exception as e:  # noqa: BLE001 - the CLI never shows a traceback unasked
        if os.environ.get("TWIN_DEBUG"):
            raise
        print(
            one_line(f"twin {args.command}: unexpected error: {type(e).__name__}: {e}", 300)
            + " (set TWIN_DEBUG=1 for the traceback)",
            file=sys.stderr,
        )
        return 1


if __name__ == "__main__":
    sys.exit(main())
