"""Command-line pieces shared by the subcommands: the input error of those with options of
their own (``avs-jax scene``, ``avs-jax bench``) and the ``--set`` option."""

from __future__ import annotations

import argparse


class UsageError(ValueError):
    """A bad command-line value: the message names the option, the value and what is allowed
    (reported before anything is built or compiled)."""


def add_overrides_option(parser: argparse.ArgumentParser) -> None:
    """Add the repeatable ``--set SECTION.KEY=VALUE`` config override, collected into
    ``args.overrides`` (a list of strings, in the order given)."""
    parser.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="SECTION.KEY=VALUE",
        help="override a config value (repeatable)",
    )
