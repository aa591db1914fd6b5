"""What every ``avs-jax`` subcommand does with an input error: one line on stderr,
``avs-jax COMMAND: error: MESSAGE``, and exit status 2, before any folder or file is made.

:mod:`avs_jax.cli` catches :data:`USER_ERRORS` for the subcommands it runs itself; the
subcommands with a ``main(argv) -> int`` of their own (report, compare, contrast, power,
merge) answer through :func:`print_result` or :func:`failed`, so that they behave alike
whether started as ``avs-jax COMMAND`` or as ``python -m avs_jax.MODULE``.
"""

from __future__ import annotations

import re
import sys
from collections.abc import Callable
from typing import TypeVar

from avs_jax.config import ConfigError

USER_ERRORS = (ConfigError, OSError)
"""Errors that are the input's fault (a bad value, file or folder): one line and exit 2."""

Result = TypeVar("Result")


def error_line(command: str, error: BaseException) -> str:
    """``avs-jax COMMAND: error: MESSAGE`` on one line: newlines in the message become
    spaces, a message that starts with ``COMMAND:`` loses it (no doubled prefix), and an
    OSError reads ``FILE: REASON``."""
    if isinstance(error, OSError) and error.strerror:
        message = f"{error.filename}: {error.strerror}" if error.filename else error.strerror
    else:
        message = str(error)
    message = re.sub(r"\s*\n\s*", " ", message.strip())
    if message.startswith(f"{command}:"):
        message = message[len(command) + 1 :].lstrip()
    return f"avs-jax {command}: error: {message}"


def failed(command: str, error: BaseException) -> int:
    """Print ``error`` as :func:`error_line` on stderr; returns the exit status 2."""
    print(error_line(command, error), file=sys.stderr)
    return 2


def print_result(command: str, build: Callable[[], Result], render: Callable[[Result], str]) -> int:
    """Build a subcommand's result and print it rendered (markdown or JSON) on stdout.

    Args:
      command: the subcommand's name, for the error line.
      build: makes the result; raises one of :data:`USER_ERRORS` for bad input.
      render: the result as text (printed as it is, no newline added).

    Returns:
      The exit status: 0, or 2 (nothing printed on stdout) where ``build`` raised one of
      :data:`USER_ERRORS`.
    """
    try:
        result = build()
    except USER_ERRORS as e:
        return failed(command, e)
    print(render(result), end="")
    return 0
