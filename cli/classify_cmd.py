"""`gaitsim classify FILE_OR_DIR...`: gaits, lags and tilts from recorded episodes."""
from __future__ import annotations

import json
from pathlib import Path
from typing import List, Optional

import typer

from gaitsim_cli.common import EXIT_FAILED, fail, warn

COLUMNS = ["file", "status", "speed_target", "speed", "stride_period", "duty_factor", "flight_fraction",
           "lag1", "lag2", "gait", "steady", "tilt_pair1", "tilt_pair2"]


def classify(
    paths: List[Path] = typer.Argument(..., help="episode files, or folders holding them"),
    fmt: str = typer.Option("table", "--format", help="table | csv | json"),
    timeline: bool = typer.Option(False, "--timeline", help="gait stride by stride (for ramps)"),
    table_out: Optional[Path] = typer.Option(None, "--table", help="also write the 3x3 tilt table (Markdown)"),
    warmup: Optional[float] = typer.Option(None, help="override the warm-up discarded, s"),
) -> None:
    """Name the gait of each episode (and, with --timeline, of each stride)."""
    import pandas as pd

    from gaitsim.analysis import classify_file, gait_timeline
    from gaitsim.analysis.summary import _analysis_config
    from gaitsim.analysis.table import tilt_table_markdown
    from gaitsim.record import EpisodeFileError, read_episode

    if fmt not in ("table", "csv", "json"):
        fail(f"--format {fmt!r}: expected table, csv or json")
    files = []
    for p in paths:
        if p.is_dir():
            files += sorted(p.rglob("*.h5"))
        elif p.exists():
            files.append(p)
        else:
            fail(f"{p}: no such file or folder")
    rows, skipped = [], 0
    for path in files:
        try:
            if timeline:
                traces, attrs = read_episode(path)
                a = _analysis_config(attrs)
                if warmup is not None:
                    a.warmup = warmup
                for r in gait_timeline(traces, attrs, a):
                    rows.append({"file": str(path), **r})
            else:
                a = None
                if warmup is not None:
                    traces, attrs = read_episode(path)
                    a = _analysis_config(attrs)
                    a.warmup = warmup
                rows.append(classify_file(path, a))
        except EpisodeFileError as exc:
            warn(f"skipped {exc}")
            skipped += 1
    df = pd.DataFrame(rows)
    if fmt == "csv":
        typer.echo(df.to_csv(index=False), nl=False)
    elif fmt == "json":
        typer.echo(json.dumps(json.loads(df.to_json(orient="records")), indent=1))
    elif not df.empty:
        cols = [c for c in (df.columns if timeline else COLUMNS) if c in df.columns]
        typer.echo(df[cols].to_string(index=False, float_format=lambda v: f"{v:.3f}"))
    if table_out is not None and not timeline and not df.empty:
        table_out.write_text(tilt_table_markdown(df))
        typer.echo(f"wrote {table_out}")
    if skipped:
        warn(f"{skipped} of {len(files)} files skipped")
        raise typer.Exit(EXIT_FAILED)
    if not files:
        fail("no episode files found")
