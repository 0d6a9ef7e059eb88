"""Study: how strongly the k2 = 0 body damps a once-per-stride pitch rhythm (gap 1, measured).

    python studies/pitch_modes.py bodies [--csv F]   # five bodies x six speeds
    python studies/pitch_modes.py top    [--csv F]   # the top point's stance hip and leg gains, 2.7 m/s
    python studies/pitch_modes.py top_candidates     # studies/top_pitch.py's candidates C and D, 2.4 and 2.7 m/s
    python studies/pitch_modes.py bodies --set physics.engine=mujoco   # any grid, with overrides on every run

The paper's model pitches once per stride at high speed without load feedback (Fig. 2); ours
pitches twice per stride at every speed. A kick to the whole body's pitch rate
(`perturbation.time`, `perturbation.pitch_rate`) excites both rhythms; each stride's pitch is
projected on the once- and twice-per-stride harmonics (phase from the stride's LF swing onset, so
a shift of the gait's phase does not count), the same run without the kick is subtracted stride by
stride, and the decay of what is left gives a factor per stride for each rhythm: near 0 strongly
damped, 1 undamped, above 1 the rhythm grows (the 1:1 lock). Shipped body and the Fig. 2 body of
`studies/pitch_resonance.py` (hip PD from the vertical, hips +-0.18 m, stance leg damping 10 N s/m).
"""
from __future__ import annotations

import argparse
import itertools

import numpy as np


KICK_TIME, KICK = 10.0, 0.5          # s, rad/s
BODIES = {
    "shipped": [],
    "shipped, leg damping 10": ["pd.stance.length_kd=10"],
    "vertical hip PD": ["pd.hip_reference=vertical"],
    "vertical, hips 0.18, damping 40": ["pd.hip_reference=vertical", "model.geometry.hip_x=0.18"],
    "Fig. 2 body": ["pd.hip_reference=vertical", "model.geometry.hip_x=0.18", "pd.stance.length_kd=10"],
}
SPEEDS = [0.23, 1.08, 1.48, 1.85, 2.26, 2.7]
# the speed parameters of the top speed_map point (2.70 m/s), on the shipped body
TOP = {f"top: hip kp {kp}, leg kp {lk}": [f"speed_map.7.stance_hip_kp={kp}", f"speed_map.7.stance_length_kp={lk}"]
       for kp in (13, 17, 21, 25) for lk in (2000, 2500, 3000)}
import top_pitch  # noqa: E402  (studies/ is the script's folder, hence on sys.path)
CANDIDATES = {"shipped top": [], "top C": top_pitch.overrides(top_pitch.CANDIDATE_C),
              "top D": top_pitch.overrides(top_pitch.CANDIDATE_D)}
GRIDS = {"bodies": (BODIES, SPEEDS), "top": (TOP, [2.7]), "top_candidates": (CANDIDATES, [2.4, 2.7])}
SETTINGS = {**BODIES, **TOP, **CANDIDATES}


def harmonics(traces) -> tuple[np.ndarray, np.ndarray]:
    """Per stride after 5 s: its start time and its complex once- and twice-per-stride pitch parts."""
    from gaitsim.analysis.events import swing_onsets
    from gaitsim.analysis.gaits import strides
    from gaitsim.analysis.summary import stride_harmonics
    t, pitch = traces["time"], traces["body/pitch"]
    st = [s for s in strides(swing_onsets(traces), 0.05, t_from=5.0)
          if ((t >= s.start) & (t < s.start + s.period)).sum() >= 8]
    return np.array([s.start for s in st]), stride_harmonics(t, pitch, st)


def decay_per_stride(excess: np.ndarray, floor: float = 1e-5, n: int = 8) -> float:
    """exp(slope) of log(excess) over the first ``n`` whole strides after the kick's stride, those
    above ``floor`` rad (the runs are identical before the kick, so anything left is the kick's)."""
    e = excess[1:n + 1]
    k = np.flatnonzero(e > floor)
    if len(k) < 3:
        return 0.0
    return float(np.exp(np.polyfit(k, np.log(e[k]), 1)[0]))


def one(job: dict) -> dict:
    from gaitsim import load_config, run_episode
    from quick import MODEL
    base = (["feedback.k2=0", f"speed={job['target']}", "seed=0", "duration=20"] + SETTINGS[job["body"]]
            + list(job.get("extra", ())))
    ref = run_episode(load_config(MODEL, base))
    kicked = run_episode(load_config(MODEL, base + [f"perturbation.time={KICK_TIME}", f"perturbation.pitch_rate={KICK}"]))
    row = dict(job, status=f"{ref.status}/{kicked.status}")
    if ref.status != "ok" or kicked.status != "ok":
        return row
    t_ref, h_ref = harmonics(ref.traces)
    t_k, h_k = harmonics(kicked.traces)
    # stride by stride: the runs share every stride up to the kick, so the indices correspond
    i0 = int(np.searchsorted(t_k, KICK_TIME, side="right")) - 1   # the stride the kick falls in
    n = min(len(t_ref), len(t_k))
    diff = h_k[i0:n] - h_ref[i0:n]
    for i, name in enumerate(("1x", "2x")):
        row[f"decay_{name}"] = decay_per_stride(np.abs(diff[:, i]))
        row[f"kick_{name}_deg"] = float(np.degrees(np.abs(diff[1, i]))) if len(diff) > 1 else float("nan")
        row[f"steady_{name}_deg"] = float(np.degrees(np.median(np.abs(h_ref[t_ref < KICK_TIME, i]))))
    return row


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("grid", choices=sorted(GRIDS))
    ap.add_argument("--csv")
    ap.add_argument("--set", dest="extra", action="append", default=[], metavar="KEY=VALUE",
                    help="an override applied to every run after the body's (e.g. physics.engine=mujoco)")
    args = ap.parse_args()
    settings, speeds = GRIDS[args.grid]
    jobs = [dict(body=b, target=v, extra=tuple(args.extra)) for b, v in itertools.product(settings, speeds)]
    import pandas as pd
    from multiprocessing import get_context
    with get_context("spawn").Pool(2) as pool:
        df = pd.DataFrame(pool.map(one, jobs))
    if args.csv:
        df.to_csv(args.csv, index=False)
    pd.set_option("display.width", 250)
    print(df.to_string(index=False, float_format=lambda v: f"{v:.3f}"))
