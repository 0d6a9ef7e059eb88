"""Helpers shared by the commands: error printing and exit codes (see docs/errors.md)."""
from __future__ import annotations

import sys

import typer

# 0: the command did its work (an episode that fell is a result, too)
# 1: a run failed (physics diverged, the file could not be written, files skipped by classify)
# 2: bad input (config, --set, URDF, paths); nothing was run and no file was written
# 130: interrupted by Ctrl-C (SIGINT); no partial file is left
EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT, EXIT_INTERRUPTED = 0, 1, 2, 130


def fail(message: str, code: int = EXIT_BAD_INPUT) -> None:
    """Print ``error: message`` (every line prefixed) on stderr and exit with ``code``."""
    for line in str(message).splitlines() or [""]:
        typer.echo(f"error: {line}", err=True)
    raise typer.Exit(code)


def warn(message: str) -> None:
    print(f"warning: {message}", file=sys.stderr)
