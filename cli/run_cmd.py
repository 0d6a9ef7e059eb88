"""`gaitsim run CONFIG`: one episode to one HDF5 file, with a short summary."""
from __future__ import annotations

from pathlib import Path
from typing import List, Optional

import typer

from gaitsim_cli.common import EXIT_FAILED, fail


def run(
    config: Path = typer.Argument(..., help="episode config (YAML)"),
    set_: Optional[List[str]] = typer.Option(None, "--set", help="override a key: --set feedback.k2=0.08"),
    out: Optional[Path] = typer.Option(None, "--out", help="HDF5 file to write (default results/<config>.h5)"),
    force: bool = typer.Option(False, "--force", help="overwrite an existing output file"),
) -> None:
    """Run one episode headless and write its traces to HDF5."""
    from gaitsim.analysis import summarize
    from gaitsim.config import ConfigError, load_config
    from gaitsim.episode import run_episode

    try:
        cfg = load_config(config, set_ or [])
    except ConfigError as exc:
        fail(str(exc))
    out = out or Path("results") / f"{config.stem}.h5"
    if out.exists() and not force:
        fail(f"{out} exists; use --force to overwrite it")
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        fail(f"cannot create output folder {out.parent}: {exc.strerror}")
    interrupted = {"flag": False}
    try:
        result = run_episode(cfg)
    except ConfigError as exc:
        fail(str(exc))
    except KeyboardInterrupt:
        interrupted["flag"] = True
        fail("interrupted: no file written", EXIT_FAILED)
    try:
        result.save(out)
    except OSError as exc:
        fail(f"cannot write {out}: {exc}", EXIT_FAILED)
    row = summarize(result.traces, result.attrs())
    _print_summary(row, out, result)
    if result.status == "diverged":
        raise typer.Exit(EXIT_FAILED)


def _print_summary(row: dict, out: Path, result) -> None:
    def f(key, fmt="{:.3f}"):
        v = row.get(key)
        return "-" if v is None else (fmt.format(v) if isinstance(v, float) else str(v))

    duty = " ".join(f"{leg}={f('duty_' + leg, '{:.2f}')}" for leg in ("LF", "RF", "LH", "RH"))
    typer.echo(f"status        {result.status} at t={result.end_time:.2f} s {result.reason}".rstrip())
    typer.echo(f"speed         {f('speed')} m/s (target {f('speed_target')})")
    typer.echo(f"stride        {f('stride_period')} s  ({f('stride_frequency')} Hz, {f('strides', '{}')} strides)")
    typer.echo(f"duty factor   {duty}  flight {f('flight_fraction', '{:.2f}')}")
    typer.echo(f"lags          pair1 (RF/LH) {f('lag1')}  pair2 (LF/RH) {f('lag2')}  fore LF/RF {f('lag_fore')}")
    typer.echo(f"gait          {row.get('gait')} ({'steady' if row.get('steady') else 'not steady'})")
    typer.echo(f"pitch         mean {f('pitch_mean', '{:.4f}')} rad, amplitude {f('pitch_amplitude', '{:.4f}')} rad")
    typer.echo(f"sim rate      {result.steps_per_second:,.0f} steps/s ({result.wall_time:.2f} s wall)")
    typer.echo(f"wrote         {out}")
