"""`gaitsim classify FILE_OR_DIR...`: gaits, lags and tilts from recorded episodes.

A folder with a manifest.csv (a sweep's output) is read through its manifest: the table
lists each episode with its swept values, and episodes.csv and episodes_tilt_table.md are written there.
"""
from __future__ import annotations

import json
from pathlib import Path
from typing import List, Optional

import typer

from gaitsim_cli.common import EXIT_FAILED, check_output_path, fail, warn

COLUMNS = ["file", "status", "speed_target", "speed", "stride_period", "duty_factor", "flight_fraction",
           "lag1", "lag2", "gait", "steady", "footfall_order", "tilt_pair1", "tilt_pair2"]


def classify(
    paths: List[Path] = typer.Argument(..., help="episode files, or folders holding them"),
    fmt: str = typer.Option("table", "--format", help="table | csv | json"),
    timeline: bool = typer.Option(False, "--timeline", help="gait stride by stride (for ramps)"),
    table_out: Optional[Path] = typer.Option(None, "--table", help="also write the 3x3 tilt table (Markdown)"),
    warmup: Optional[float] = typer.Option(None, help="override the warm-up discarded, s (not with --timeline)"),
) -> None:
    """Name the gait of each episode (and, with --timeline, of each stride)."""
    import pandas as pd

    from gaitsim.analysis import classify_file, gait_timeline
    from gaitsim.analysis.summary import _analysis_config
    from gaitsim.analysis.table import rule_tables_markdown
    from gaitsim.record import EpisodeFileError, read_episode

    if fmt not in ("table", "csv", "json"):
        fail(f"--format {fmt!r}: expected table, csv or json")
    if warmup is not None and not warmup >= 0:
        fail(f"--warmup {warmup:g}: expected a time >= 0 s")
    if timeline and warmup is not None:
        fail("--warmup does not apply to --timeline: a timeline starts after the start-up (initial.startup)")
    if table_out is not None:
        if timeline:
            fail("--table writes the 3x3 table of whole episodes; it cannot be combined with --timeline")
        check_output_path(table_out, "--table", "tilt_table.md")
    files, sweeps = [], []
    for p in paths:
        if p.is_dir() and (p / "manifest.csv").exists():
            sweeps.append(p)   # a sweep folder: its manifest names the episodes
        elif p.is_dir():
            files += sorted(p.rglob("*.h5"))
        elif p.exists():
            files.append(p)
        else:
            fail(f"{p}: no such file or folder")
    sweep_rows, swept_keys, skipped = [], [], 0
    for p in sweeps:
        if timeline:
            from gaitsim.sweep import read_manifest
            m = read_manifest(p)
            files += [p / f for f in m["file"] if isinstance(f, str) and f]
            continue
        d, problems, keys = _classify_sweep(p, warmup)
        for msg in problems:
            warn(f"skipped {msg}")
        skipped += len(problems)
        sweep_rows.append(d)
        swept_keys += [k for k in keys if k not in swept_keys]
    rows = []
    for path in files:
        try:
            if timeline:
                traces, attrs = read_episode(path)
                a = _analysis_config(attrs)
                tl = gait_timeline(traces, attrs, a)
                if not tl:
                    warn(f"{path}: no whole stride after the start-up (the episode ended at "
                         f"{float(attrs.get('end_time', float('nan'))):g} s)")
                rows += [{"file": str(path), **r} for r in tl]
            else:
                a = None
                if warmup is not None:
                    traces, attrs = read_episode(path)
                    a = _analysis_config(attrs)
                    a.warmup = warmup
                rows.append(classify_file(path, a))
                _warn_if_nothing_left(path, rows[-1], warmup)
        except EpisodeFileError as exc:
            warn(f"skipped {exc}")
            skipped += 1
    df = pd.DataFrame(rows)
    if sweep_rows:
        df = pd.concat([d for d in sweep_rows + [df] if not d.empty], ignore_index=True) if any(
            not d.empty for d in sweep_rows + [df]) else df
    if fmt == "csv":
        typer.echo(df.to_csv(index=False), nl=False)
    elif fmt == "json":
        typer.echo(json.dumps(json.loads(df.to_json(orient="records")), indent=1))
    elif not df.empty:
        if timeline:
            cols = list(df.columns)
        else:
            lead = ["episode"] + swept_keys if sweep_rows else []
            # a swept key shadows the summary figure of that name (sweeping speed: measured_speed)
            rest = [f"measured_{c}" if f"measured_{c}" in df.columns else c for c in COLUMNS]
            rest = [c for c in rest if c not in lead]
            cols = [c for c in dict.fromkeys(lead + rest) if c in df.columns]
        typer.echo(df[cols].to_string(index=False, float_format=lambda v: f"{v:.3f}"))
    if table_out is not None and not df.empty:
        from gaitsim.atomic import write_text_atomic
        try:
            write_text_atomic(table_out, rule_tables_markdown(_steady_filled(df)))
        except OSError as exc:
            fail(f"--table {table_out}: {exc.strerror or exc}; not written", EXIT_FAILED)
        typer.echo(f"wrote {table_out}")
    n_files = len(files) + sum(len(d) for d in sweep_rows)
    if "load_record" in df and not timeline:
        old = int((df["load_record"] == "sampled").sum())
        if old:
            warn(f"{old} of {len(df)} episodes were recorded before the loads were averaged between samples "
                 "(no physics.load_record): their load_diff_* figures come from one physics step per sample "
                 "and may be aliased by landing spikes (docs/hdf5.md); rerun them to compare")
    if skipped:
        warn(f"{skipped} of {n_files} files skipped")
        raise typer.Exit(EXIT_FAILED)
    if not n_files:
        fail("no episode files found")


def _warn_if_nothing_left(path: Path, row: dict, warmup: Optional[float]) -> None:
    """An episode with no stride after the warm-up is named 'none'; say why when the warm-up is the cause."""
    end = row.get("end_time")
    if not row.get("strides") and warmup is not None and isinstance(end, float) and end <= warmup:
        warn(f"{path}: --warmup {warmup:g} s is not shorter than the episode ({end:g} s): nothing left to classify")


def _steady_filled(df):
    """Rows without figures (failed episodes) count as not steady in the 3x3 table."""
    d = df.copy()
    if "steady" in d.columns:
        d["steady"] = d["steady"].map(lambda v: isinstance(v, (bool, int)) and bool(v) or str(v) == "True")
    return d


def _classify_sweep(folder: Path, warmup: Optional[float]):
    """A sweep folder: classify its manifest's episodes; write episodes.csv and episodes_tilt_table.md there."""
    from gaitsim.analysis.table import rule_tables_markdown
    from gaitsim.atomic import write_text_atomic
    from gaitsim.sweep import _read_meta, classify_sweep

    df, problems = classify_sweep(folder, warmup)
    keys = [k for k in (_read_meta(folder).get("swept_keys") or []) if k in df.columns]
    write_text_atomic(folder / "episodes.csv", df.to_csv(index=False))
    write_text_atomic(folder / "episodes_tilt_table.md", rule_tables_markdown(_steady_filled(df)))
    typer.echo(f"wrote {folder / 'episodes.csv'} and {folder / 'episodes_tilt_table.md'}", err=True)
    return df, problems, keys
