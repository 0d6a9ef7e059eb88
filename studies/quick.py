"""Tuning helper: run a list of override sets in parallel and print summary rows.

    python studies/quick.py 'speed=1.1 feedback.k2=0' 'speed=1.08 speed_map.3.stance_hip_target=-0.6'
    python studies/quick.py '@hip-only-map speed=2.72 cpg.s=1.5'   # on the earlier speed path
"""
from __future__ import annotations

import argparse
import sys
from multiprocessing import get_context
from pathlib import Path

import pandas as pd

BASE = ["duration=15", "analysis.warmup=5"]
MODEL = Path(__file__).resolve().parents[1] / "configs" / "model.yaml"
# The speed path before the top-speed study (commit 6461829): only the stance hip target and gain
# vary with speed, so cpg.s and the pd leg values set on the command line apply at every speed.
HIP_ONLY_MAP = ("speed_map=[" + ", ".join(
    f"{{speed: {v}, stance_hip_target: {t}, stance_hip_kp: {k}}}" for v, t, k in [
        (0.23, -0.30, 4.0), (0.46, -0.45, 5.5), (0.74, -0.60, 7.5), (1.08, -0.75, 9.0), (1.48, -0.90, 11.0),
        (1.85, -1.00, 13.0), (2.14, -1.05, 15.0), (2.43, -1.10, 17.0), (2.72, -1.15, 19.0)]) + "]")
COLS = ["ov", "status", "speed", "stride_period", "duty_factor", "flight_fraction", "lag1", "lag2",
        "rf_phase", "gait", "steady", "pitch_mean", "pitch_amplitude", "leg_body", "tilt_pair1", "tilt_pair2",
        "gait_counts"]


def run_overrides(overrides: list[str], config=MODEL) -> dict:
    """One episode of ``config`` with BASE then ``overrides`` applied; its summary row."""
    from gaitsim.analysis import summarize
    from gaitsim.config import load_config
    from gaitsim.episode import run_episode
    r = run_episode(load_config(config, BASE + overrides))
    return summarize(r.traces, r.attrs())


def run_with_step(step, overrides: list[str], config=MODEL) -> dict:
    """``run_overrides`` with the episode loop's controller step replaced by ``step`` (a wrapper of
    ``gaitsim.controller.control_step``; None: the shipped one), in this process only."""
    import gaitsim.episode as episode
    from gaitsim.controller import control_step
    if step is not None:
        episode.control_step = step
    try:
        return run_overrides(overrides, config)
    finally:
        episode.control_step = control_step


def job_row(job: dict, overrides: list[str]) -> dict:
    """One 20 s episode of a grid study's ``job`` (its k2 if it has one, target speed, seed) after
    ``overrides``; the summary row with the job's fields added."""
    k2 = [f"feedback.k2={job['k2']}"] if "k2" in job else []
    row = run_overrides(overrides + k2 + [f"speed={job['target']}", f"seed={job['seed']}", "duration=20"])
    row.update(job)
    return row


def setting_row(job: dict) -> dict:
    """``job_row`` for a grid study's job whose ``setting`` is a space-separated override set ('shipped': none)."""
    return job_row(job, [] if job["setting"] == "shipped" else job["setting"].split())


def run_grid_study(grids: dict) -> None:
    """The command line of a study of override settings: ``grids`` maps a name to (settings, k2 or a list of
    k2 values, seeds, target speeds); every combination is one 20 s episode (``setting_row``), printed by
    ``run_study`` one line per setting, k2 and target."""
    import itertools
    args = study_args(grids)
    settings, k2s, seeds, speeds = grids[args.grid]
    k2s = k2s if isinstance(k2s, list) else [k2s]
    jobs = [dict(setting=c, k2=k, target=t, seed=s) for c, k, t, s in itertools.product(settings, k2s, speeds, seeds)]
    run_study(setting_row, jobs, ["setting", "k2", "target"], args.csv)


def one(ov: str) -> dict:
    # "@hip-only-map" stands for HIP_ONLY_MAP (it has spaces, so it cannot be typed in one word)
    parts = [HIP_ONLY_MAP if p == "@hip-only-map" else p for p in ov.split()]
    cfgfile = MODEL
    if parts and parts[0].endswith(".yaml"):
        cfgfile, parts = parts[0], parts[1:]
    row = run_overrides(parts, cfgfile)
    row["ov"] = ov
    return row


def seeds_side_by_side(df: pd.DataFrame, keys: list[str]) -> pd.DataFrame:
    """One row per setting (``keys``): each seed's gait ('~' = not steady, FELL), median speed and pitch."""
    df = df.assign(g=df.gait.where(df.steady, "~" + df.gait.astype(str)).where(df.status == "ok", "FELL"))
    return df.groupby(keys).apply(lambda x: pd.Series({
        "gaits by seed": " ".join(x.sort_values("seed").g), "speed": x.speed.median(),
        "pitch_amp_deg": 57.2958 * x.pitch_amplitude.median(),
        "pitch_1x_deg": 57.2958 * x.pitch_1x.median(), "pitch_2x_deg": 57.2958 * x.pitch_2x.median()}),
        include_groups=False).reset_index()


def study_args(grids: dict) -> argparse.Namespace:
    """The command line every grid study shares: a grid name from ``grids`` and ``--csv``."""
    ap = argparse.ArgumentParser()
    ap.add_argument("grid", choices=sorted(grids))
    ap.add_argument("--csv", help="also write every episode's summary row here")
    return ap.parse_args()


def run_study(one, jobs: list, keys: list[str], csv: str | None = None, chunksize: int = 2) -> None:
    """Run ``one(job)`` for every job on 2 processes, optionally write every row to ``csv``, and
    print one line per setting (``keys``) with the seeds side by side."""
    with get_context("spawn").Pool(2) as pool:
        df = pd.DataFrame(pool.map(one, jobs, chunksize=chunksize))
    if csv:
        df.to_csv(csv, index=False)
    pd.set_option("display.width", 250, "display.max_rows", 500, "display.max_colwidth", 120)
    print(seeds_side_by_side(df, keys).to_string(index=False, float_format=lambda v: f"{v:.3f}"))


def run_all(ovs: list[str]) -> pd.DataFrame:
    with get_context("spawn").Pool(2) as pool:
        rows = pool.map(one, ovs)
    return pd.DataFrame(rows)


if __name__ == "__main__":
    df = run_all(sys.argv[1:])
    pd.set_option("display.width", 250, "display.max_columns", 40, "display.max_colwidth", 70)
    print(df[[c for c in COLS if c in df]].to_string(float_format=lambda v: f"{v:.3f}"))
