"""The `bsdrake` command line: one parser, its subcommands from each command group,
and the one way an entry point (the CLI or a study script) reports errors.

User mistakes (bad YAML, a malformed chromosome) print one line and exit 2;
Ctrl-C exits 130 without a traceback.
"""

from __future__ import annotations

import argparse
import signal
import sys
from collections.abc import Callable

from bsdrake.cli import (
    follow_commands,
    library_commands,
    map_commands,
    robot_commands,
    robustness_commands,
    search_commands,
)
from bsdrake.cli.options import Parser
from bsdrake.core.errors import Interrupted, UserError, interrupts_as_keyboard_interrupt

COMMAND_GROUPS = (
    search_commands,
    library_commands,
    follow_commands,
    robustness_commands,
    map_commands,
    robot_commands,
)


def build_parser() -> argparse.ArgumentParser:
    parser = Parser(
        prog="bsdrake",
        description="bsdrake: emergent locomotion of a modular brittle-star robot on Drake",
    )
    sub = parser.add_subparsers(dest="command", required=True, parser_class=Parser)
    for group in COMMAND_GROUPS:
        group.add_commands(sub)
    return parser


def report_errors(command: Callable[[], int], prog: str = "bsdrake") -> int:
    """Run an entry point the one way: a user mistake is one line and exit
    code 2, Ctrl-C or SIGTERM exits 130 and says how to resume, and only a
    bug shows a traceback."""
    # Ctrl-C must reach a run even when a shell started us with SIGINT
    # ignored (as non-interactive shells do for background jobs).
    signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        with interrupts_as_keyboard_interrupt():
            return command()
    except UserError as e:
        print(f"{prog}: error: {e}", file=sys.stderr)
        return e.exit_code
    except Interrupted as e:
        print(f"{prog}: {e}", file=sys.stderr)
        return 130
    except KeyboardInterrupt:
        print(f"{prog}: interrupted", file=sys.stderr)
        return 130


def main(argv: list[str] | None = None) -> int:
    if argv is None:  # the `bsdrake` command: with a faster malloc, when one is installed
        from bsdrake.cli.allocator import preload_and_reexec

        preload_and_reexec(sys.argv[1:])
    args = build_parser().parse_args(argv)
    return report_errors(lambda: args.func(args))


if __name__ == "__main__":
    sys.exit(main())
