"""`gaitsim animate FILE.h5`: a stick-figure movie of a recorded episode (gaitsim.animation)."""
from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer

from gaitsim_cli.common import EXIT_FAILED, check_output_path, fail


def animate(
    path: Path = typer.Argument(..., help="an episode file (.h5)"),
    out: Optional[Path] = typer.Option(None, "--out", help="movie file, .gif (or .mp4 with ffmpeg); "
                                       "default: the episode's name with .gif"),
    start: Optional[float] = typer.Option(None, help="first simulated second shown (default: the last --duration s)"),
    duration: float = typer.Option(2.0, help="simulated seconds shown"),
    fps: int = typer.Option(25, help="frames per second of the movie"),
    slowdown: float = typer.Option(4.0, help="how many times slower than real time it plays"),
    dpi: int = typer.Option(100, help="resolution: the 7 x 4.2 inch figure is 700 x 420 pixels at 100"),
) -> None:
    """Draw a recorded episode as a stick-figure movie with its footfalls (the paper's Movie 1)."""
    from gaitsim.analysis.kinematics import BodyShapeError
    from gaitsim.animation import AnimationError, animate as write_movie
    from gaitsim.record import EpisodeFileError

    if not path.is_file():
        fail(f"{path}: no such episode file")
    out = out or path.with_suffix(".gif")
    check_output_path(out, "--out", "movie.gif")
    try:
        write_movie(path, out, start=start, duration=duration, fps=fps, slowdown=slowdown, dpi=dpi)
    except (AnimationError, BodyShapeError, EpisodeFileError) as exc:
        fail(str(exc))
    except OSError as exc:
        fail(f"--out {out}: {exc.strerror or exc}; not written", EXIT_FAILED)
    typer.echo(f"wrote {out}")
