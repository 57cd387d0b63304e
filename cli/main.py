"""The `plan` command: `plan spec.task` compiles, plans, writes the plan file and the recording.

This module builds the parser of every subcommand and dispatches to the module that runs it (commands.py:
run, check, graph, verify; sweep.py: sweep); those call the library and print, and never import this one.
"""

from __future__ import annotations

import argparse
import difflib
import os
import signal
import sys
from pathlib import Path

from leafwise.compiler.errors import names_hint
from leafwise.errors import LeafwiseError, UsageError, UserError

from . import sweep
from .usage import EXIT_USAGE, Terminated, interrupted_exit

SUBCOMMANDS = ("run", "check", "graph", "verify", "export", "sweep")


class _Parser(argparse.ArgumentParser):
    """argparse whose mistakes become one UsageError (exit 2, with a hint), not a usage dump."""

    def error(self, message: str):
        raise UsageError(message, None, "run `plan --help` for the usage")

    def unknown(self, extra: list[str], command: str | None) -> UsageError:
        """The error of arguments no flag took: an unknown flag (the subcommand's flags as the hint) or one
        positional argument too many."""
        sub = self.subcommands.choices.get(command, self) if command else self
        bad = extra[0].split("=")[0]
        if bad.startswith("-"):
            return UsageError(f"unknown flag {bad!r}", None, names_hint("flag", bad, _flags(sub)))
        return UsageError(f"unexpected argument {bad!r}", None, sub.format_usage().strip())


def _flags(parser: argparse.ArgumentParser) -> list[str]:
    """Every --flag of `parser` and of its subcommands."""
    out = []
    for action in parser._actions:
        out += [s for s in action.option_strings if s.startswith("--")]
        if isinstance(action, argparse._SubParsersAction):
            for sub in action.choices.values():
                out += _flags(sub)
    return list(dict.fromkeys(out))


def _parser() -> _Parser:
    p = _Parser(prog="plan", description="Compile a .task file, plan it, write the plan and a recording.")
    sub = p.add_subparsers(dest="command", parser_class=_Parser)
    run = sub.add_parser("run", help="compile and plan (also: plan SPEC)")
    run.add_argument("spec", help="the .task file")
    run.add_argument("--seed", type=int, help="random seed (default: the spec's, else 0)")
    run.add_argument("--out", help="the plan file (default: ./<spec>.plan.json)")
    run.add_argument("--rrd", help="the Rerun recording (default: next to the plan, .rrd)")
    run.add_argument("--no-rrd", action="store_true", help="do not write a recording")
    run.add_argument("--time-limit", type=float, metavar="SECONDS", help="planning time limit")
    run.add_argument("--iterations", type=int, help="iteration limit")
    run.add_argument("--adaptive", action="store_true", help="learn transition probabilities while searching")
    run.add_argument(
        "--optimize",
        type=float,
        metavar="SECONDS",
        help="wall-time cap on shortening the plan (default 1; 0: off)",
    )
    run.add_argument(
        "--portfolio",
        type=int,
        metavar="K",
        help="plan K seeds at once (the spec's seed and the next K-1); the first verified plan wins",
    )
    run.add_argument(
        "--cluster", metavar="tcp://HOST:PORT", help="run the portfolio's members on a Dask cluster"
    )
    run.add_argument("--quiet", action="store_true", help="print nothing but errors")
    check = sub.add_parser("check", help="compile only: report the graph's size")
    check.add_argument("spec")
    check.add_argument(
        "--feasibility",
        action="store_true",
        help="also try each transition out of the start and into the goal a few times and report what fails",
    )
    graph = sub.add_parser("graph", help="print the constraint graph's states and edges")
    graph.add_argument("spec")
    graph.add_argument("--dot", help="also write the graph in Graphviz DOT to this file")
    verify = sub.add_parser("verify", help="check a plan file against the task it was made for")
    verify.add_argument("plan")
    verify.add_argument("--task", help="the .task file (default: the one the plan names)")
    verify.add_argument("--quiet", action="store_true")
    export = sub.add_parser("export", help="write a plan's trajectories, one per robot, for a controller")
    export.add_argument("plan")
    export.add_argument("--format", choices=("csv", "jsonl"), default="csv", help="default: csv")
    export.add_argument(
        "--out", help="a folder (one file per robot) or a .csv/.jsonl file (default: the plan's)"
    )
    export.add_argument("--quiet", action="store_true")
    sweep.add_parser(sub)
    p.subcommands = sub
    return p


def _misspelt_command(word: str) -> bool:
    """`chek`: a word close to a subcommand, not a file (`plan SPEC` runs a spec)."""
    if word.startswith("-") or "." in word or "/" in word or Path(word).exists():
        return False
    return bool(difflib.get_close_matches(word, SUBCOMMANDS, n=1, cutoff=0.7))


def _args(argv: list[str]) -> argparse.Namespace:
    if argv and argv[0] not in SUBCOMMANDS and argv[0] not in ("-h", "--help"):
        if _misspelt_command(argv[0]):
            raise UsageError(
                f"unknown command {argv[0]!r}", None, names_hint("command", argv[0], SUBCOMMANDS)
            )
        argv = ["run", *argv]
    parser = _parser()
    args, extra = parser.parse_known_args(argv)
    if extra:
        raise parser.unknown(extra, args.command)
    if args.command is None:
        raise UsageError(
            "nothing to do",
            None,
            "usage: plan SPEC.task [--seed N] [--out PLAN] "
            "[--rrd REC] [--time-limit S] [--quiet]; or plan check|graph|verify|export|sweep ...",
        )
    _no_empty_values(parser.subcommands.choices[args.command], args)
    return args


def _no_empty_values(parser: argparse.ArgumentParser, args: argparse.Namespace) -> None:
    """An empty argument (`--out ""`, `plan ""`) is a mistake, not the flag left out: a script's unset
    variable would otherwise write to the default place, or nowhere."""
    for action in parser._actions:
        value = getattr(args, action.dest, None)
        if not isinstance(value, str) or value.strip():
            continue
        if action.option_strings:
            name = max(action.option_strings, key=len)
            hint = f"give {name} a value, or leave the flag out for its default"
        else:
            name = action.dest.upper()
            hint = _POSITIONAL_HINTS.get(action.dest, f"give {name}")
        raise UsageError(f"{name} is empty ({value!r})", None, hint)


_POSITIONAL_HINTS = {
    "spec": "give the path of a .task file, e.g. specs/door.task",
    "plan": "give a plan file written by `plan SPEC`",
}


def _terminate(signum, frame):
    raise Terminated


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    previous = None
    try:  # SIGTERM becomes an interruption like Ctrl-C: the same cleanup, one line, exit 143
        previous = signal.signal(signal.SIGTERM, _terminate)
    except ValueError:  # not the main thread (main() called from a worker thread): leave SIGTERM alone
        pass
    try:
        args = _args(argv)
        if args.command == "run" and not args.no_rrd:  # the recording's writer imports rerun meanwhile
            from leafwise.runtime.recording.process import start_writer

            start_writer()
        if args.command == "sweep":
            return sweep.sweep(args)
        from . import commands  # the compiler and the runtime: imported once a subcommand needs them

        return getattr(commands, args.command)(args)
    except UserError as err:
        print(err.format(), file=sys.stderr)
        return EXIT_USAGE
    except LeafwiseError as err:
        print(f"plan: error: {err}", file=sys.stderr)
        return EXIT_USAGE
    except Terminated as err:
        print("plan: terminated", file=sys.stderr)
        return interrupted_exit(err)
    except KeyboardInterrupt as err:
        print("plan: interrupted", file=sys.stderr)
        return interrupted_exit(err)
    except BrokenPipeError:  # `plan graph SPEC | head`: the reader left; exit as a shell tool does
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())  # the exit's flush goes nowhere
        return 128 + signal.SIGPIPE
    finally:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)


if __name__ == "__main__":
    sys.exit(main())
