"""Helpers shared by the commands: error printing and exit codes (see docs/errors.md)."""
from __future__ import annotations

import sys
from pathlib import Path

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


def check_output_path(out: Path, option: str, example: str) -> None:
    """Refuse, before any work, an output file path that is a folder or whose folder cannot be made
    (a regular file on the way); make the folder. ``example`` is a file name for the message."""
    if out.is_dir():
        fail(f"{option} {out}: is a folder, expected a file name such as {out / example}")
    blocker = next((p for p in [out.parent, *out.parent.parents] if p.exists()), None)
    if blocker is not None and not blocker.is_dir():
        fail(f"{option} {out}: cannot create folder {out.parent}: {blocker} is a file")
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        fail(f"{option} {out}: cannot create folder {out.parent} ({exc.strerror or exc})")
