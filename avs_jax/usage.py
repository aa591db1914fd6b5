"""Command-line input errors of the subcommands with options of their own (``avs-jax
scene``, ``avs-jax bench``)."""

from __future__ import annotations


class UsageError(ValueError):
    """A bad command-line value: the message names the option, the value and what is allowed
    (reported before anything is built or compiled)."""
