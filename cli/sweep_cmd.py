"""`gaitsim sweep CONFIG`: many episodes from a sweep config, in parallel, resumable."""
from __future__ import annotations

from pathlib import Path
from typing import List, Optional

import typer

from gaitsim_cli.common import EXIT_FAILED, fail, warn


def sweep(
    config: Path = typer.Argument(..., help="sweep config (YAML with base: and sweep:)"),
    out: Optional[Path] = typer.Option(None, "--out", help="output folder (default results/<config name>/)"),
    workers: Optional[int] = typer.Option(None, "--workers", help="worker processes (default: the CPU count)"),
    set_: Optional[List[str]] = typer.Option(None, "--set", help="override a key in every episode: --set duration=5"),
    force: bool = typer.Option(False, "--force", help="rerun every episode, finished or not"),
    dry_run: bool = typer.Option(False, "--dry-run", help="list the episodes and what would run; run nothing"),
    executor: str = typer.Option("process", "--executor", help="process | dask | serial"),
    scheduler: Optional[str] = typer.Option(None, "--scheduler", help="Dask scheduler address (with --executor dask)"),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="no progress bar"),
) -> None:
    """Run a sweep: one HDF5 file per episode (named by config hash) and a manifest.csv."""
    from gaitsim.config import ConfigError
    from gaitsim.sweep import check_executor, load_sweep, plan_sweep, run_sweep

    try:
        sw = load_sweep(config, set_ or [])
        check_executor(executor, workers, scheduler)   # before a dry run too, so it says what a run would
    except ConfigError as exc:  # SweepError included
        fail(str(exc))
    if dry_run:
        _, out_dir, items = plan_sweep(sw, out, force=force)
        for m in sw.warnings:
            warn(m)
        width = max((len(i.episode.name) for i in items), default=7)
        typer.echo(f"{'episode':<{width}}  {'file':<15}  state")
        for i in items:
            state = "done" if i.state == "done" else ("rerun" if i.file_status else "run")
            note = f" ({i.file_status})" if i.file_status and i.state != "done" else ""
            typer.echo(f"{i.episode.name:<{width}}  {i.episode.file:<15}  {state}{note}")
        n = sum(i.state == "todo" for i in items)
        typer.echo(f"{len(items)} episodes, {n} to run, into {out_dir}/")
        return
    try:   # Ctrl-C and SIGTERM: run_sweep stops, keeps the manifest consistent and raises KeyboardInterrupt
        df = run_sweep(sw, out=out, workers=workers, force=force, executor=executor,
                       scheduler=scheduler, progress=not quiet, log=warn)
    except ConfigError as exc:  # SweepError included
        fail(str(exc))
    except KeyboardInterrupt:
        out_dir = out or sw.default_out()
        fail(f"interrupted: running episodes stopped, finished ones kept; {out_dir}/manifest.csv is up to date. "
             f"Run the same command again to resume.", EXIT_FAILED)
    st = df.attrs.get("sweep", {})
    counts = df["status"].value_counts().to_dict() if not df.empty else {}
    shown = ", ".join(f"{n} {s}" for s, n in sorted(counts.items()))
    typer.echo(f"{len(df)} episodes ({shown}); ran {st.get('ran', 0)}, skipped {st.get('skipped', 0)} finished")
    typer.echo(f"wrote {Path(st.get('out', out or sw.default_out())) / 'manifest.csv'}")
    failed = df[~df["status"].isin(["ok", "fell"])] if not df.empty else df
    if len(failed):
        for _, r in failed.head(10).iterrows():
            warn(f"{r['episode']}: {r['status']} {r.get('reason', '') if isinstance(r.get('reason'), str) else ''}")
        if len(failed) > 10:
            warn(f"... and {len(failed) - 10} more; see the manifest")
        raise typer.Exit(EXIT_FAILED)

