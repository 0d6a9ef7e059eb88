"""Study (session 18): can cand7e's canters lean back into their own cells of the 3x3 table (gap 6)?

    python studies/canter_lean.py point9 [--csv F]   # the 2.33 m/s point's stance hip target x gain
    python studies/canter_lean.py GRID   [--csv F]   # the other grids below (others9, band)
    python studies/canter_lean.py ramps FOLDER...       # the R/L-canter strides of finished ramps, by cell
    python studies/canter_lean.py figure OUT.png CSV... # in-phase pair's tilt and lag of the grids' canters
    python studies/canter_lean.py loads FOLDER...       # the canters' in-phase pair: pitch and load by window
    python studies/canter_lean.py unloading FOLDER...   # ... and over the window its feet unload in
    python studies/canter_lean.py decompose FOLDER...   # ... that window's load rebuilt from the legs' commands
    python studies/canter_lean.py stances FOLDER...     # every steady gait's pairs: lag and stance by stride

cand7e (docs/reproduction.md, section 6, gap 2) has its R/L-canters at the paper's 2.2-2.45 m/s, but over the
pair that stays in phase the body reads tilted down (about +0.015 rad against the 0.005 rad level band), so most
sit in a gallop cell; at the 2.33 m/s point's own target (stance hip -0.90 rad / 10 N m/rad) they lean further
back and 7 of 12 read level there. These grids move one speed-map point of cand7e at a time and run k2 = 0.07
(seeds 0-5) and k2 = 0 (seed 0) at one or two targets, reading each canter's pair tilts.
"""
from __future__ import annotations

import itertools
import sys
from collections import Counter
from pathlib import Path

from quick import MODEL, run_overrides, run_study, study_args

CAND7E_MODEL = Path(__file__).resolve().parent / "damped_hip_c_model.yaml"
CAND7E = ["speed_map.2.s=1.45", "speed_map.3.s=1.45",
          "speed_map.8.stance_hip_target=-0.825", "speed_map.8.stance_hip_kp=11"]


def cand7e_row(job: dict) -> dict:
    """One 20 s episode of cand7e with the job's ``setting`` (space-separated overrides) added; a setting that
    starts with the word "shipped" runs on the shipped model (configs/model.yaml) instead."""
    shipped = job["setting"].startswith("shipped")
    ov = ["duration=20", *([] if shipped else CAND7E), *job["setting"].split()[shipped:],
          f"feedback.k2={job['k2']}", f"speed={job['target']}", f"seed={job['seed']}"]
    row = run_overrides(ov, MODEL if shipped else CAND7E_MODEL)
    row.update(job)
    return row


def point(i: int, **values) -> str:
    return " ".join(f"speed_map.{i}.{k}={v}" for k, v in values.items())


CANTERS = ("R-canter", "L-canter")
CAND7G = f"{point(8, stance_hip_target=-0.85)} {point(9, stance_hip_target=-0.975, s=1.6)}"   # on top of CAND7E


GRIDS = {
    # (settings, targets[, seeds]): k2 = 0.07 on every seed (0-5 unless given), k2 = 0 on the first
    "point9": ([point(9, stance_hip_target=t, stance_hip_kp=k)
                for t, k in itertools.product([-0.90, -0.975, -1.05], [8.5, 10.0, 11.5])], [2.25, 2.33]),
    # the other speed parameters of the 2.33 m/s point, at a hip that levels the in-phase pair at 2.25 m/s target
    "others9": ([point(9, stance_hip_target=-0.975, stance_hip_kp=10.0, **{k: v})
                 for k, vs in [("s", [1.5, 1.6, 1.85]), ("stance_length_kp", [1200, 2000, 2500]),
                               ("swing_length_target", [0.105, 0.130])] for v in vs], [2.25, 2.33]),
    # the 2.33 m/s point at s 1.6 (its canters level at its own target) and the 2.03 m/s point steeper, across the band
    "band": ([point(9, stance_hip_target=-0.975, stance_hip_kp=10.0, s=1.6) + " " + point(8, stance_hip_target=t)
              for t in [-0.825, -0.85, -0.875, -0.90]], [2.03, 2.10, 2.18, 2.25, 2.33, 2.40]),
    # the stance hip's damping, the one constant cand7e's path changes, on cand7g's canters and the shipped ones
    "kd": ([f"{CAND7G} pd.stance.hip_kd={kd}"
            for kd in (0.5, 0.6, 0.7, 0.85, 1.0)], [2.18, 2.33]),
    "kd_shipped": ([f"shipped pd.stance.hip_kd={kd}" for kd in (1.0, 0.9, 0.8, 0.7)], [1.55, 1.6]),
    # cand7g's canter band at half the time step (the shipped canter band was step-sensitive; section 2)
    "timestep": ([f"{CAND7G} physics.timestep={dt}" for dt in (0.0005, 0.00025)], [2.03, 2.18, 2.25, 2.33]),
    # cand7g's 2.63 m/s point leaning the fast half of the canter band forward, towards the gallop (lower s,
    # shallower stance hip target)
    "top10": ([f"{CAND7G} {point(10, s=v, stance_hip_target=t)}" for v in (1.25, 1.1, 0.95) for t in (-0.90, -0.80)],
              [2.40, 2.50, 2.63]),
    # an external pitch damper (perturbation.pitch_damping, N m s/rad) on the shipped canters and on cand7g's: does
    # slowing the body's turning make the in-phase pair's lag follow its tilt?
    "damper": ([f"shipped perturbation.pitch_damping={c}" for c in (0.0, 0.5, 1.0, 2.0, 4.0)], [1.55, 1.6]),
    "damper7g": ([f"{CAND7G} perturbation.pitch_damping={c}" for c in (0.0, 0.5, 1.0, 2.0, 4.0)], [2.18, 2.33]),
    # cand7g across its canter band every 0.05 m/s of target, on held-out seeds (none of them chose its points)
    "fine": ([CAND7G], [round(2.0 + 0.05 * i, 2) for i in range(11)], range(30, 36)),
}


def in_phase(gait):
    """Per row of an R/L-canter ``gait`` column: the pair its name has in phase ('pair2' of an R-canter, 'pair1' of
    an L-canter), from the names' cells of the 3x3 table."""
    import numpy as np

    from gaitsim.analysis.gaits import GAIT_TABLE
    level = {g: f"pair{cell.index('level') + 1}" for cell, g in GAIT_TABLE.items() if g in CANTERS}
    return np.array([level[g] for g in gait])


def in_phase_pair(df):
    """Per R/L-canter row: (tilt pitch, lag) of the pair its name has in phase, rad and stride."""
    import numpy as np
    second = in_phase(df.gait) == "pair2"
    return np.where(second, df.pitch_pair2, df.pitch_pair1), np.where(second, df.lag2, df.lag1)


def ramp_canter_cells(folders: list[str]) -> None:
    """For each folder's k2 > 0 ramps: R/L-canter strides (stride-by-stride timeline) in their own cell or not."""
    from gaitsim.analysis.gaits import GAIT_TABLE
    from gaitsim.report import collect
    for out in map(Path, folders):
        counts = Counter()
        for r in collect(out)[1]:
            for s in r["timeline"] if r["k2"] > 0 else []:
                if s["gait"] in CANTERS:
                    own = GAIT_TABLE.get((s["tilt_pair1"], s["tilt_pair2"])) == s["gait"]
                    counts[(r["ramp_kind"], own)] += 1
        for kind in ("accel", "decel"):
            own, n = counts[(kind, True)], counts[(kind, True)] + counts[(kind, False)]
            print(f"{out}: {kind} R/L-canter strides in their own cell: {own} of {n}")


def in_phase_loads(folders: list[str]) -> None:
    """For each finished main job: the strides of its steady unperturbed R/L-canters, the pair their name has in
    phase; per window of the pair's common stance (whole, last half, last quarter), the median pitch and fore-minus-
    hind load, their correlation, and how often the load's and the pitch's sign point the way the lag goes."""
    import numpy as np

    from gaitsim.report import WINDOWS, collect
    for out in map(Path, folders):
        st = collect(out)[2]
        canter = st.gait.isin(CANTERS)
        st = st[(st.k2 > 0) & st.episode_steady & (st.gait == st.episode_gait) & canter]
        st = st[st.push.fillna(0) == 0] if "push" in st else st
        pair = in_phase(st.gait)
        lag = np.where(pair == "pair2", st.lag2, st.lag1)
        print(f"{out}: {len(st)} in-phase pair-strides, median lag {np.nanmedian(lag):+.3f}")
        for w in sorted(WINDOWS, reverse=True):
            pitch = np.where(pair == "pair2", st[f"pitch_pair2_w{w}"], st[f"pitch_pair1_w{w}"])
            load = np.where(pair == "pair2", st[f"load_diff_pair2_w{w}"], st[f"load_diff_pair1_w{w}"])
            ok = np.isfinite(pitch) & np.isfinite(load) & np.isfinite(lag)
            p, ld, lg = pitch[ok], load[ok], lag[ok]
            off = ld == 0   # both feet unloaded through the window (already off the ground): no load difference
            r = np.corrcoef(p[~off], ld[~off])[0, 1] if (~off).sum() > 2 and np.ptp(ld[~off]) > 0 else float("nan")
            # lag > 0 (fore first) <-> hind more loaded (fore - hind < 0) <-> nose up (pitch < 0)
            way = np.mean((lg > 0) == (ld < 0), where=~off) if (~off).any() else float("nan")
            print(f"  last {w:.0%}: pitch {np.degrees(np.median(p)):+.2f} deg, fore - hind load "
                  f"{np.median(ld[~off]) if (~off).any() else float('nan'):+.2f} N ({off.mean():.0%} of strides with "
                  f"both feet unloaded), r(pitch, load) {r:+.2f}; the lag's way: load {way:.0%}, "
                  f"pitch {np.mean((lg > 0) == (p < 0)):.0%}")


def _unloading_strides(out: Path):
    """Per stride of a finished main job's steady unperturbed R/L-canters: the in-phase pair's feet from their peak
    combined load to the last sample either foot is loaded (> 1 N) before the pair's first swing onset. Yields
    (summary row, traces, attributes, fore leg, hind leg, window slice, lag in strides (+ fore first), the two
    swing-onset samples (fore, hind), stride period)."""
    import numpy as np
    import pandas as pd

    from gaitsim.analysis.events import _rising_index
    from gaitsim.analysis.gaits import PAIRS
    from gaitsim.record import read_episode
    d = pd.read_csv(out / "summary.csv")
    d = d[d.gait.isin(CANTERS) & d.steady & (d.push == 0) & ~d.ramp & (d.k2 > 0)]
    if "pitch_damping" not in d:
        d = d.assign(pitch_damping=0.0)
    for c in d.itertuples():
        traces, attrs = read_episode(out / c.file)
        t, swing, load = traces["time"], traces["legs/swing"].astype(bool), traces["legs/load"]
        fore, hind = PAIRS[in_phase([c.gait])[0]]
        rising = _rising_index(swing)   # per leg, the samples where its swing flag turns on
        onset = {k: rising[k] for k in (fore, hind)}
        of = onset[fore][t[onset[fore]] > 5.0]
        if len(of) < 3 or not len(onset[hind]):
            continue
        period = float(np.median(np.diff(t[of])))
        for i in of:
            j = onset[hind][np.argmin(abs(t[onset[hind]] - t[i]))]
            if abs(t[j] - t[i]) > 0.3 * period:
                continue
            a, b = np.searchsorted(t, t[min(i, j)] - 0.55 * period), min(i, j)
            both = load[a:b, fore] + load[a:b, hind]
            if both.max() <= 0:
                continue
            k0 = a + int(np.argmax(both))
            loaded = np.flatnonzero(both[k0 - a:] > 1.0)
            if len(loaded) < 3:
                continue
            yield c, traces, attrs, fore, hind, slice(k0, k0 + loaded[-1] + 1), (t[j] - t[i]) / period, (i, j), period


def unloading_window(folders: list[str]) -> None:
    """For each finished main job's steady unperturbed R/L-canters, stride by stride, over the window the in-phase
    pair's feet unload in (``_unloading_strides``): the mean fore - hind load, pitch and pitch rate, against the
    pair's lag (+ fore first)."""
    import numpy as np
    import pandas as pd
    for out in map(Path, folders):
        rows = []
        for c, traces, _, fore, hind, w, lag, _, _ in _unloading_strides(out):
            t, load, pitch = traces["time"], traces["legs/load"], traces["body/pitch"]
            rate = np.gradient(pitch, t)
            rows.append(dict(damping=c.pitch_damping, lag=lag, load=np.mean(load[w, fore] - load[w, hind]),
                             pitch=np.degrees(np.mean(pitch[w])), rate=np.degrees(np.mean(rate[w]))))
        for damping, r in pd.DataFrame(rows).groupby("damping"):
            label = f"{out}" + (f", pitch damper {damping:g} N m s/rad" if damping else "")
            print(f"{label}: {len(r)} strides; medians: lag {r.lag.median():+.3f}, "
                  f"fore - hind load {r.load.median():+.2f} N, "
                  f"pitch {r.pitch.median():+.2f} deg, pitch rate {r.rate.median():+.1f} deg/s (+ turning nose-down); "
                  f"r(load, pitch) {np.corrcoef(r.load, r.pitch)[0, 1]:+.2f}, r(load, rate) "
                  f"{np.corrcoef(r.load, r.rate)[0, 1]:+.2f}, r(lag, load) {np.corrcoef(r.lag, r.load)[0, 1]:+.2f}")


PARTS = ("knee_spring", "knee_damper", "hip_spring", "hip_damper")   # the rebuilt load's parts, N


def _leg_forces(traces: dict, attrs: dict, stance: dict) -> list[dict]:
    """Per leg, whole-episode arrays: its foot's vertical load rebuilt from the leg's commands (foot massless and at
    rest: F cos(a) - (tau / L) sin(a)) in the knee's and the hip's spring and damper parts (``PARTS``; the dampers
    from the stance PD's kd and the recorded rates), the horizontal ground force rebuilt the same way (+ forward),
    the leg's angle from the vertical (rad, + foot forward) and the foot's lever arm ahead of the torso (m)."""
    import numpy as np

    from gaitsim.analysis.kinematics import foot_positions, skeleton_of
    t, pitch = traces["time"], traces["body/pitch"]
    feet = foot_positions(traces, skeleton_of(attrs))
    out = []
    for leg in range(4):
        length, hip = traces["legs/length"][:, leg], traces["legs/hip_angle"][:, leg]
        f, tau = traces["legs/knee_force"][:, leg], traces["legs/hip_torque"][:, leg]
        a = hip - pitch
        knee_d = -stance["length_kd"] * np.gradient(length, t)
        hip_d = -stance["hip_kd"] * np.gradient(hip, t)
        out.append(dict(knee_spring=(f - knee_d) * np.cos(a), knee_damper=knee_d * np.cos(a),
                        hip_spring=-(tau - hip_d) / length * np.sin(a), hip_damper=-hip_d / length * np.sin(a),
                        fx=-(f * np.sin(a) + tau / length * np.cos(a)), angle=a,
                        arm=feet[:, leg, 0] - traces["body/x"]))
    return out


def decompose(folders: list[str], settled: bool = True) -> None:
    """For each finished main job's steady unperturbed R/L-canters, over the window the in-phase pair's feet unload
    in: each foot's load rebuilt from its leg's commands (``_leg_forces``; F the knee force along the leg, + extending,
    tau the hip torque, + forward, L the leg length, a the leg's angle from the vertical = hip angle - pitch), the
    fore - hind difference split into the knee's and the hip's spring and damper parts, with the pair's leg lengths
    and angles, touchdown offsets, stance difference and ground-force moments: which part makes the pair hind-loaded
    late while the body is tilted nose-down?"""
    import numpy as np
    import pandas as pd
    import yaml

    from gaitsim.analysis.events import swing_ends, swing_onsets
    for out in map(Path, folders):
        rows, episode = [], None
        for c, traces, attrs, fore, hind, w, lag, onsets, period in _unloading_strides(out):
            if traces is not episode:   # once per episode, not per stride: what every stride of it reads
                episode, t = traces, traces["time"]
                stance = yaml.safe_load(attrs["config"])["pd"]["stance"]   # both feet are in stance in the window
                ends, starts = swing_ends(traces), swing_onsets(traces)
                pitch_acc = np.gradient(np.gradient(traces["body/pitch"], t), t)
                legs = _leg_forces(traces, attrs, stance)
            # the samples of the window with both feet on the ground: a foot in the air has no load but its leg
            # still commands a force, and its lower leg's weight (2.5 N) no longer cancels in the difference
            both = np.zeros(len(t), bool)
            both[w] = True
            both &= (traces["legs/load"][:, fore] > 3.0) & (traces["legs/load"][:, hind] > 3.0)
            full = both.copy()
            if settled:   # and 7 samples (14 ms) from either foot's landing or lift-off: no landing spike (the window
                # starts at the pair's peak combined load, often the later foot's landing spike)
                for k in range(1, 8):
                    both &= np.roll(full, k) & np.roll(full, -k)
            if both.sum() < 3:
                continue
            w = both
            row = dict(lag=lag, load=0.0, rebuilt=0.0, samples=int(both.sum()), pitch=np.degrees(np.mean(
                traces["body/pitch"][w])), pitch_acc=np.degrees(np.mean(pitch_acc[w])), moment_vertical=0.0,
                moment_horizontal=0.0)
            # per leg the vertical load rebuilt part by part, and the two feet's ground forces about the torso's
            # centre of mass, + nose-up (only this pair is loaded in the window): the vertical loads at the feet's
            # lever arms, the horizontal forces (rebuilt as the loads were, + forward) at the torso's height
            for leg, sign, name in ((fore, 1, "fore"), (hind, -1, "hind")):
                g = legs[leg]
                for k in PARTS:
                    row[k] = row.get(k, 0.0) + sign * np.mean(g[k][w])
                row["rebuilt"] += sign * np.mean(sum(g[k] for k in PARTS)[w])
                row["load"] += sign * np.mean(traces["legs/load"][w, leg])
                row[f"length_{name}"] = np.mean(traces["legs/length"][w, leg])
                row[f"angle_{name}"] = np.degrees(np.mean(g["angle"][w]))
                row[f"fx_{name}"] = np.mean(g["fx"][w])
                row["moment_vertical"] += np.mean((g["arm"] * traces["legs/load"][:, leg])[w])
                row["moment_horizontal"] += np.mean((traces["body/z"] * g["fx"])[w])
            # the pair's touchdowns, + fore first, in strides as the lag: the CPG's (each leg's swing end before the
            # onset, refined: events.swing_ends) and the foot's (its first sample on the ground after that swing end)
            cpg, foot = [], []
            for leg, onset in zip((fore, hind), onsets):
                before = ends[leg][ends[leg] < t[onset]]
                cpg.append(before[-1] if len(before) else np.nan)
                down = np.flatnonzero((t >= cpg[-1]) & (t <= t[onset]) & traces["legs/contact"][:, leg]) \
                    if len(before) else []
                foot.append(t[down[0]] if len(down) else np.nan)
            lift = [starts[leg][np.argmin(abs(starts[leg] - t[onset]))] for leg, onset in zip((fore, hind), onsets)]
            row["touchdown_lag"] = (cpg[1] - cpg[0]) / period
            # fore - hind CPG stance, refined onsets and ends (lag = touchdown offset - stance difference)
            row["stance_diff"] = (lift[0] - cpg[0] - (lift[1] - cpg[1])) / period
            row["foot_touchdown_lag"] = (foot[1] - foot[0]) / period
            rows.append(row)
        r = pd.DataFrame(rows)
        print(f"{out}: {len(r)} strides; medians over the unloading window (fore - hind, N):")
        for k in ("load", "rebuilt", "knee_spring", "knee_damper", "hip_spring", "hip_damper"):
            print(f"  {k:12s} {r[k].median():+6.2f}  r(lag, {k}) {np.corrcoef(r.lag, r[k])[0, 1]:+.2f}")
        print(f"  touchdown offset (CPG swing ends) {r.touchdown_lag.median():+.4f} (r with the lift-off lag "
              f"{np.corrcoef(r.lag, r.touchdown_lag)[0, 1]:+.2f}), feet {r.foot_touchdown_lag.median():+.4f}; CPG "
              f"stance fore - hind {r.stance_diff.median():+.4f} stride, the rule's way (sign of the pitch) in "
              f"{np.mean(np.sign(r.stance_diff) == np.sign(r.pitch)):.0%}")
        print(f"  ground forces about the torso's centre of mass (+ nose-up): vertical {r.moment_vertical.median():+.2f} "
              f"N m, horizontal {r.moment_horizontal.median():+.2f} N m (forward force fore {r.fx_fore.median():+.2f} N, "
              f"hind {r.fx_hind.median():+.2f} N); pitch acceleration {r.pitch_acc.median():+.0f} deg/s^2 (+ nose-down)")
        print(f"  lag {r.lag.median():+.3f}; pitch {r.pitch.median():+.2f} deg; leg length fore "
              f"{1000 * r.length_fore.median():.1f} mm, hind {1000 * r.length_hind.median():.1f} mm; leg angle "
              f"fore {r.angle_fore.median():+.1f} deg, hind {r.angle_hind.median():+.1f} deg")


def stances_by_stride(folders: list[str]) -> None:
    """For each finished main job, stride by stride (the report's stride table, ``gaitsim.report.collect``): the
    steady unperturbed k2 > 0 episodes' strides of their own gait, each pair by the role the gait's name gives it;
    per gait and role the median pitch, lag, fore - hind CPG stance and touchdown offset (lag + stance difference),
    and the shares going the rule's way by lag (sign opposite to the pitch) and by stance (the pitch's sign)."""
    import numpy as np

    from gaitsim.analysis.gaits import GAIT_TABLE
    from gaitsim.analysis.table import ROLE
    from gaitsim.report import collect
    named = {g: cell for cell, g in GAIT_TABLE.items()}
    for out in map(Path, folders):
        episodes, _, st = collect(out)
        plain = episodes[(episodes.push.fillna(0) == 0) & (episodes.pitch_damping.fillna(0) == 0)].file   # no probes
        st = st[(st.k2 > 0) & st.episode_steady & (st.gait == st.episode_gait) & st.gait.isin(named)
                & st.file.isin(set(plain))]
        print(f"{out}: {len(st)} strides")
        for g, rows in st.groupby("gait"):
            for k in (1, 2):
                pitch, lag, sd = (rows[f"pitch_pair{k}"].to_numpy(), rows[f"lag{k}"].to_numpy(),
                                  rows[f"stance_diff_pair{k}"].to_numpy())
                ok = np.isfinite(pitch) & np.isfinite(lag) & np.isfinite(sd)
                pitch, lag, sd = pitch[ok], lag[ok], sd[ok]
                print(f"  {g:10s} {ROLE[named[g][k - 1]]:10s} {len(lag):5d} pair-strides: pitch "
                      f"{np.degrees(np.median(pitch)):+.2f} deg, lag {np.median(lag):+.3f}, stance fore - hind "
                      f"{np.median(sd):+.4f}, touchdown offset {np.median(lag + sd):+.3f}; the rule's way by lag "
                      f"{np.mean(np.sign(lag) == -np.sign(pitch)):.0%}, by stance {np.mean(np.sign(sd) == np.sign(pitch)):.0%}")


def figure(png: str, csvs: list[str]) -> None:
    """The canters of the grids' CSVs: the in-phase pair's tilt against the mean pitch, and its lag against its tilt."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    import pandas as pd

    from gaitsim.config import load_config
    level = load_config(CAND7E_MODEL).analysis.tilt_threshold   # the 3x3 table's level band, rad
    df = pd.concat([pd.read_csv(c) for c in csvs])
    df = df[(df.k2 > 0) & df.steady & df.gait.isin(CANTERS)]
    tilt, lag = in_phase_pair(df)
    deg = np.degrees
    fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.6), constrained_layout=True)
    a.axhspan(-deg(level), deg(level), color="0.85", lw=0)
    b.axvspan(-deg(level), deg(level), color="0.85", lw=0)
    a.scatter(deg(df.pitch_mean), deg(tilt), s=9, c=df.speed, cmap="viridis")
    a.set(xlabel="mean pitch [deg] (+ nose-down)", ylabel="in-phase pair's tilt [deg]",
          title="grey: the 'level' band")
    sc = b.scatter(deg(tilt), lag, s=9, c=df.speed, cmap="viridis")
    b.axhline(0.05, color="k", lw=0.8, ls="--")
    b.axhline(-0.05, color="k", lw=0.8, ls="--")
    b.set(xlabel="in-phase pair's tilt [deg]", ylabel="its lag [stride] (+ fore first)",
          title="dashed: the 0.05 split threshold")
    fig.colorbar(sc, ax=b, label="speed [m/s]")
    fig.suptitle(f"{len(df)} steady R/L-canters, cand7e's path with one or two points moved "
                 "(studies/canter_lean.py)", fontsize=9)
    fig.savefig(png, dpi=120)


if __name__ == "__main__":
    if sys.argv[1:2] == ["ramps"]:
        sys.exit(ramp_canter_cells(sys.argv[2:]))
    if sys.argv[1:2] == ["unloading"]:
        sys.exit(unloading_window(sys.argv[2:]))
    if sys.argv[1:2] == ["stances"]:
        sys.exit(stances_by_stride(sys.argv[2:]))
    if sys.argv[1:2] == ["decompose"]:
        sys.exit(decompose(sys.argv[2:]))
    if sys.argv[1:2] == ["loads"]:
        sys.exit(in_phase_loads(sys.argv[2:]))
    if sys.argv[1:2] == ["figure"]:
        sys.exit(figure(sys.argv[2], sys.argv[3:]))
    args = study_args(GRIDS)
    settings, targets, *seeds = GRIDS[args.grid]
    seeds = list(seeds[0]) if seeds else list(range(6))   # k2 = 0.07 on these, k2 = 0 on the first
    jobs = [dict(setting=c, k2=k2, target=t, seed=s) for c in settings for t in targets
            for k2, s in [(0.0, seeds[0])] + [(0.07, s) for s in seeds]]
    run_study(cand7e_row, jobs, ["setting", "k2", "target"], args.csv)
