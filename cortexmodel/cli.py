"""The ``cortexmodel`` command line: a thin layer over the library.

Each subpackage that offers commands has a ``commands`` module with ``register(subparsers)``;
handlers import the heavy libraries (brian2, matplotlib) only when they run.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence

from cortexmodel import __version__
from cortexmodel.errors import CortexmodelError

COMMAND_MODULES = (
    "cortexmodel.circuit.commands",
    "cortexmodel.opposition.commands",
    "cortexmodel.hand.commands",
    "cortexmodel.selector.commands",
    "cortexmodel.sim.commands",
    "cortexmodel.analysis.commands",
    "cortexmodel.experiments.commands",
)


def _load_command_modules():
    modules = []
    for name in COMMAND_MODULES:
        try:
            modules.append(importlib.import_module(name))
        except ModuleNotFoundError as err:
            if err.name is not None and name.startswith(err.name):
                continue  # that part of the framework is not installed in this checkout
            raise
    return modules


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="cortexmodel",
        description="Iberall (1987), A Neural Model of Human Prehension, as a runnable model.",
    )
    parser.add_argument("--version", action="version", version=f"cortexmodel {__version__}")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND")
    for module in _load_command_modules():
        module.register(subparsers)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        return int(args.func(args) or 0)
    except CortexmodelError as err:
        print(f"cortexmodel {args.command}: error: {err}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # e.g. piped into `head`
        sys.stderr.close()
        return 0
    except KeyboardInterrupt:
        print(f"cortexmodel {args.command}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
