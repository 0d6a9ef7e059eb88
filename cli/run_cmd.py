"""`gaitsim run CONFIG`: one episode to one HDF5 file, with a short summary.

Exit codes (docs/errors.md): 0 a result was written (status ok or fell), 1 the physics diverged
(file written) or the file could not be written, 2 bad input (nothing run, nothing written),
130 Ctrl-C (nothing written).
"""
from __future__ import annotations

import os
import signal
import tempfile
from pathlib import Path
from typing import List, Optional

import typer

from gaitsim_cli.common import EXIT_FAILED, EXIT_INTERRUPTED, check_output_path, fail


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
    _check_output(out, force, config.stem)

    stop = {"requested": False}

    def on_sigint(signum, frame):
        if stop["requested"]:  # a second Ctrl-C: abort at once
            raise KeyboardInterrupt
        stop["requested"] = True

    typer.echo(f"running {cfg.name}: {cfg.duration:g} s simulated -> {out} (Ctrl-C stops, writes nothing)", err=True)
    try:
        previous = signal.signal(signal.SIGINT, on_sigint)
    except ValueError:  # not the main thread (an embedding caller): Ctrl-C stays theirs
        previous = None
    try:
        try:
            result = run_episode(cfg, stop=lambda: stop["requested"])
        except ConfigError as exc:  # the URDF: missing, unparsable, wrong masses or joints
            fail(str(exc))
        except KeyboardInterrupt:
            fail("interrupted: no file written", EXIT_INTERRUPTED)
        if stop["requested"] or result.status == "interrupted":
            fail(f"interrupted at t={result.end_time:.2f} s: no file written", EXIT_INTERRUPTED)
        if out.exists() and not force:
            fail(f"{out} appeared while the episode ran; not overwritten (use --force)", EXIT_FAILED)
        try:
            result.save(out)  # atomic: a complete file or none (a Ctrl-C now waits the few ms it takes)
        except OSError as exc:
            fail(f"{exc}; no file written", EXIT_FAILED)
    finally:
        if previous is not None:
            signal.signal(signal.SIGINT, previous)
    row = summarize(result.traces, result.attrs())
    _print_summary(row, out, result)
    if result.status == "diverged":
        raise typer.Exit(EXIT_FAILED)


def _check_output(out: Path, force: bool, stem: str) -> None:
    """Refuse, before running, an --out that exists (without --force) or cannot be written."""
    if out.exists() and not out.is_dir() and not force:
        fail(f"{out} exists; use --force to overwrite it")
    check_output_path(out, "--out", stem + ".h5")
    try:
        fd, probe = tempfile.mkstemp(prefix=f".{out.name}.", suffix=".probe", dir=out.parent)
        os.close(fd)
        os.unlink(probe)
    except OSError as exc:
        fail(f"--out {out}: folder {out.parent} is not writable ({exc.strerror or exc})")


def _print_summary(row: dict, out: Path, result) -> None:
    def f(key, fmt="{:.3f}"):
        v = row.get(key)
        return "-" if v is None else (fmt.format(v) if isinstance(v, float) else str(v))

    duty = " ".join(f"{leg}={f('duty_' + leg, '{:.2f}')}" for leg in ("LF", "RF", "LH", "RH"))
    status = f"{result.status} at t={result.end_time:.2f} s"
    if result.status == "fell":
        status += f": {result.reason} (episode stopped; the file holds the traces up to the fall)"
    elif result.status == "diverged":
        status += f": {result.reason}; file written, exit code 1"
    elif result.reason:
        status += f" {result.reason}"
    typer.echo(f"status        {status}")
    warmup = result.config.analysis.warmup
    if result.end_time <= warmup:
        typer.echo(f"note          the episode ended before the analysis warm-up ({warmup:g} s): nothing to classify")
    target = f('speed_target')
    if result.end_time <= warmup or target in ("-", "nan"):   # nothing after the warm-up: say what was asked for
        sp = result.config.speed
        target = (f"{sp:g} m/s as configured" if isinstance(sp, (int, float))
                  else f"a ramp {sp.start:g} -> {sp.end:g} m/s as configured")
    typer.echo(f"speed         {f('speed')} m/s (target {target})")
    typer.echo(f"stride        {f('stride_period')} s  ({f('stride_frequency')} Hz, {f('strides', '{}')} strides)")
    typer.echo(f"duty factor   {duty}  flight {f('flight_fraction', '{:.2f}')}")
    typer.echo(f"lags          pair1 (RF/LH) {f('lag1')}  pair2 (LF/RH) {f('lag2')}  RF onset phase in the LF stride {f('rf_phase')}")
    typer.echo(f"gait          {row.get('gait')} ({'steady' if row.get('steady') else 'not steady'})")
    typer.echo(f"footfalls     {row.get('footfall_order', '-')} (diagonality {f('diagonality', '{:.2f}')})")
    typer.echo(f"pitch         mean {f('pitch_mean', '{:.4f}')} rad, amplitude {f('pitch_amplitude', '{:.4f}')} rad")
    typer.echo(f"sim rate      {result.steps_per_second:,.0f} steps/s ({result.wall_time:.2f} s wall)")
    typer.echo(f"wrote         {out}")
