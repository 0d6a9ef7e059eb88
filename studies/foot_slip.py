"""Do the feet slide on the ground, and does the friction coefficient matter? (session 16)

    python studies/foot_slip.py read results/paper     # the slides in a folder's steady constant-speed episodes
    python studies/foot_slip.py friction [--csv F]     # the medium-speed trot and canter band at other frictions
    python studies/foot_slip.py band [--csv F]         # the canter band (1.48-1.75 m/s, seeds 0-3) at 0.8-2.0
    python studies/foot_slip.py liftoff results/paper  # who ends a stance: the foot leaving or the CPG lifting it
    python studies/foot_slip.py stances results/paper  # slides over whole stances (short airs filled), for engines

A foot is a rigid sphere on the end of the leg, so a foot that does not slide rolls: its centre moves by
-radius x the leg's world rotation. What is left is the slide (gaitsim.analysis.kinematics.foot_slides,
feet placed from the traces to a micrometre of Bullet's own positions). ``read`` gives, per target speed,
the median slide over one contact of the fore and hind feet (mm, + forward), the part of it in the last
20% of the contact, and the share of contacts that slid more than 5 mm. ``friction`` reruns 0.74-1.55 m/s
target (k2 = 0.07 seeds 0-2, k2 = 0 seed 0) with the ground's friction coefficient at 0.6, 1.0 (shipped),
2.0 and 4.0 (Bullet multiplies it by the foot's 1.0): the gait, duty factor, flight and the slides.
``band`` the canter band's target speeds 1.48-1.75 m/s, k2 = 0.07, seeds 0-3, at 0.8, 1.0, 1.5 and 2.0.
``liftoff`` (session 21, the two engines' medium trot): per target speed, how long before its CPG turns to swing
a foot leaves the ground (median and quartiles, ms; near 0: the CPG lifts it, the foot stays down until then),
the leg's length then and the stance's duration (rebounds filled, as the analysis' stance).
``stances`` (session 25, to compare engines whose contact flickers: DART's and MuJoCo's raw contact breaks off for a
few milliseconds within many stances, which ``read`` counts as separate contacts): per target speed, the share of
stances (airs under the analysis' 80 ms filled) with a short air in them, the median slide over the whole stance and
over its last 20 ms (mm, fore / hind), and how much of that last-20-ms movement happened while the raw contact was off.
"""
from __future__ import annotations

import itertools
import sys
from multiprocessing import get_context
from pathlib import Path

import numpy as np
import pandas as pd

from gaitsim.analysis.footfalls import stance
from gaitsim.analysis.kinematics import contact_runs, foot_slides, skeleton_of, slide_coordinate
from gaitsim.record import read_episode
from gaitsim.report import set_probes_apart
from quick import job_row  # studies/ is the script's folder, hence on sys.path

FORE, HIND = (0, 1), (2, 3)        # column order LF, RF, LH, RH
WARMUP = 5.0                       # s, as the analysis' warm-up


def slide_row(traces: dict, attrs: dict) -> dict:
    """Median slide per contact (mm) of the fore and hind feet, its last-20% part, and the share > 5 mm."""
    d = pd.DataFrame(foot_slides(traces, skeleton_of(attrs), t_from=WARMUP),
                     columns=["leg", "time", "duration", "slide", "slide_late"])   # no contact (a fall): NaN
    row = {}
    for name, legs in (("fore", FORE), ("hind", HIND)):
        x = d[d.leg.isin(legs)]
        row[f"{name}_slide_mm"] = 1000 * x.slide.median()
        row[f"{name}_late_mm"] = 1000 * x.slide_late.median()
        row[f"{name}_over_5mm"] = (x.slide.abs() > 0.005).mean()
    return row


LAST = 0.020                       # s: the end of a stance that ``stances`` reads


def stance_rows(traces: dict, attrs: dict) -> list[dict]:
    """One row per filled stance from WARMUP on (at least 10 rows): leg, whether the raw contact broke off inside it,
    the foot's forward movement over it and over its last LAST s, and the part of the latter made with no contact."""
    t, raw = traces["time"], traces["legs/contact"].astype(bool)
    filled = stance(raw, t)
    rolled = slide_coordinate(traces, skeleton_of(attrs))
    n_last = max(1, int(round(LAST / (t[1] - t[0]))))
    rows = []
    for j in range(raw.shape[1]):
        for a, b in contact_runs(filled[:, j]):
            if t[a] < WARMUP or b - a < max(10, n_last + 1):
                continue
            step = np.diff(rolled[b - 1 - n_last:b, j])
            off = ~raw[b - n_last:b, j]                       # the sample each movement step ends on
            rows.append({"leg": j, "has_air": bool((~raw[a:b, j]).any()), "slide": rolled[b - 1, j] - rolled[a, j],
                         "slide_last": float(step.sum()), "slide_last_air": float(step[off].sum())})
    return rows


def stances(folder: Path) -> pd.DataFrame:
    parts = []
    for _, e in unperturbed(folder).iterrows():
        traces, attrs = read_episode(folder / e.file)
        parts.append(pd.DataFrame(stance_rows(traces, attrs)).assign(k2=e.k2, target=e.speed_target))
    d = pd.concat(parts)
    d["end"] = np.where(d.leg.isin(FORE), "fore", "hind")
    g = d.groupby(["k2", "target", "end"]).agg(
        stances=("slide", "size"), with_air=("has_air", "mean"), slide_mm=("slide", lambda x: 1000 * x.median()),
        last_20ms_mm=("slide_last", lambda x: 1000 * x.median()),
        last_20ms_airborne_mm=("slide_last_air", lambda x: 1000 * x.median()))
    return g.reset_index()


def unperturbed(folder: Path) -> pd.DataFrame:
    """The folder's summary rows of finished constant-speed episodes that the report's tables count (no ramps,
    no lean probes, no damped episodes: gaitsim.report.set_probes_apart)."""
    summary, _, _, _ = set_probes_apart(pd.read_csv(folder / "summary.csv"), [])
    return summary[(summary.status == "ok") & ~summary.ramp.astype(bool)]


def gait_counts(gaits: pd.Series) -> str:
    """'trot 5 L-canter 1': the gaits of a group of episodes, most common first."""
    return " ".join(f"{k} {v}" for k, v in gaits.value_counts().items())


def read(folder: Path) -> pd.DataFrame:
    rows = []
    for _, e in unperturbed(folder).iterrows():
        traces, attrs = read_episode(folder / e.file)
        rows.append({"k2": e.k2, "target": e.speed_target, "gait": e.gait, "seed": e.seed,
                     **slide_row(traces, attrs)})
    df = pd.DataFrame(rows)
    return df.groupby(["k2", "target"]).agg(
        episodes=("seed", "size"), gaits=("gait", gait_counts),
        **{c: (c, "median") for c in df.columns if c.endswith(("_mm", "_5mm"))}).reset_index()


def liftoff_leads(traces: dict, t_from: float = WARMUP) -> pd.DataFrame:
    """One row per stance that ends after ``t_from`` and is followed by a CPG swing onset: ``lead`` = swing onset
    minus the foot's lift-off (s), the leg's ``length`` at lift-off (m) and the stance's ``duration`` (s)."""
    t, swing, length = traces["time"], traces["legs/swing"].astype(bool), traces["legs/length"]
    st = stance(traces["legs/contact"].astype(bool), t)
    rows = []
    for leg in range(st.shape[1]):
        edges = np.diff(st[:, leg].astype(int))
        starts, ends = np.flatnonzero(edges == 1) + 1, np.flatnonzero(edges == -1) + 1   # first sample in / out
        for end in ends[t[ends] >= t_from]:
            onset = np.flatnonzero(swing[end - 1:, leg])     # the CPG's swing, from the last stance sample on
            began = starts[starts < end]
            if len(onset) and len(began):
                rows.append({"leg": leg, "lead": t[end - 1 + onset[0]] - t[end], "length": length[end - 1, leg],
                             "duration": t[end] - t[began[-1]]})
    return pd.DataFrame(rows, columns=["leg", "lead", "length", "duration"])


def liftoff(folder: Path) -> pd.DataFrame:
    episodes = unperturbed(folder)
    parts = []
    for _, e in episodes.iterrows():
        d = liftoff_leads(read_episode(folder / e.file)[0])
        parts.append(d.assign(k2=e.k2, target=e.speed_target))
    d = pd.concat(parts)
    gaits = episodes.groupby(["k2", "speed_target"]).gait.agg(gait_counts)
    return d.groupby(["k2", "target"]).agg(
        stances=("lead", "size"), lead_ms=("lead", lambda x: 1000 * x.median()),
        lead_q1_ms=("lead", lambda x: 1000 * x.quantile(0.25)), lead_q3_ms=("lead", lambda x: 1000 * x.quantile(0.75)),
        length_m=("length", "median"), stance_ms=("duration", lambda x: 1000 * x.median())).join(
        gaits.rename("gaits").rename_axis(["k2", "target"])).reset_index()


def one_friction(job: dict) -> dict:
    """One 20 s episode at the job's friction; its summary row (foot_slide_* are the slides' medians)."""
    return job_row(job, [f"physics.ground_friction={job['mu']}"])


GRIDS = {   # ground friction coefficients, target speeds, (k2, seeds) pairs
    "friction": ((0.6, 1.0, 2.0, 4.0), (0.74, 1.08, 1.3, 1.55), ((0.07, (0, 1, 2)), (0.0, (0,)))),
    "band": ((0.8, 1.0, 1.5, 2.0), (1.48, 1.55, 1.6, 1.65, 1.75), ((0.07, (0, 1, 2, 3)),)),
}


def friction(grid: str, csv: str | None) -> pd.DataFrame:
    mus, targets, k2_seeds = GRIDS[grid]
    jobs = [dict(mu=mu, target=t, k2=k2, seed=s) for mu, t in itertools.product(mus, targets)
            for k2, seeds in k2_seeds for s in seeds]
    with get_context("spawn").Pool(2) as pool:
        df = pd.DataFrame(pool.map(one_friction, jobs, chunksize=2))
    if csv:
        df.to_csv(csv, index=False)
    df["g"] = df.gait.where(df.steady.astype(bool), "~" + df.gait.astype(str)).where(df.status == "ok", "FELL")
    return df.groupby(["k2", "target", "mu"]).agg(
        gaits=("g", " ".join), speed=("speed", "median"), duty=("duty_factor", "median"),
        flight=("flight_fraction", "median"), fore_slide_mm=("foot_slide_fore", lambda x: 1000 * x.median()),
        hind_slide_mm=("foot_slide_hind", lambda x: 1000 * x.median())).reset_index()


if __name__ == "__main__":
    pd.set_option("display.width", 250, "display.max_rows", 200, "display.max_colwidth", 60)
    if len(sys.argv) >= 3 and sys.argv[1] == "read":
        print(read(Path(sys.argv[2])).to_string(index=False, float_format=lambda v: f"{v:.2f}"))
    elif len(sys.argv) >= 3 and sys.argv[1] == "stances":
        print(stances(Path(sys.argv[2])).to_string(index=False, float_format=lambda v: f"{v:.2f}"))
    elif len(sys.argv) >= 3 and sys.argv[1] == "liftoff":
        print(liftoff(Path(sys.argv[2])).to_string(index=False, float_format=lambda v: f"{v:.4f}"))
    elif len(sys.argv) >= 2 and sys.argv[1] in GRIDS:
        csv = sys.argv[sys.argv.index("--csv") + 1] if "--csv" in sys.argv else None
        print(friction(sys.argv[1], csv).to_string(index=False, float_format=lambda v: f"{v:.3f}"))
    else:
        sys.exit(__doc__)
