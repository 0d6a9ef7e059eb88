"""Study: can the k2 = 0 trot's body rhythm turn 1:1 at the top speed only (paper Fig. 2)?

    python studies/pitch_resonance.py spacing [--csv F]   # hip spacing x stance leg damping, k2 = 0
    python studies/pitch_resonance.py fine    [--csv F]   # finer, around the promising body, seeds 0-1
    python studies/pitch_resonance.py gaits   [--csv F]   # hips +-0.18 m with k2 = 0.07, seeds 0-3
    python studies/pitch_resonance.py k2      [--csv F]   # hips +-0.18 m with k2 = 0.03 / 0.05
    python studies/pitch_resonance.py wide_k2 [--csv F]   # hips +-0.24 m with k2 = 0.05 / 0.07
    python studies/pitch_resonance.py weak_k2 [--csv F]   # hips +-0.18 m, 10 N s/m, k2 = 0.01 / 0.02
    python studies/pitch_resonance.py filtered [--csv F]  # hips +-0.18 m, 10 N s/m, k2 = 0.07, load low-passed

Hypothesis (docs/reproduction.md, section 6, gap 1): with little pitch damping (hip PD from the
vertical, a bouncy stance leg) the body's pitch mode is excited parametrically by the twice-per-
stride loading and locks 1:1 where the stride frequency meets the pitch frequency; on the shipped
body that happens near 1.1 m/s (stride 4 Hz), where the paper's body is quietest. The pitch
frequency scales with the hip spacing d as sqrt(2 k d^2 / I), I = torso + 4 legs' mass d^2, so wider
hips should move the lock towards the top speed (stride 5.7 Hz at 2.7 m/s). Each body is a
`model.geometry` override (docs/config.md); the shipped model is not touched.
"""
from __future__ import annotations

import itertools

from quick import run_overrides, run_study, study_args  # studies/ is the script's folder, hence on sys.path

SPEEDS = [0.23, 0.74, 1.08, 1.48, 1.85, 2.26, 2.7]
GAIT_SPEEDS = [0.23, 0.35, 0.74, 1.08, 1.2, 1.3, 1.4, 1.48, 1.85, 2.1, 2.4, 2.7]   # as paper.yaml, 0.35 for 0.46
GRIDS = {
    # (hip_x m, stance leg damping N s/m, hip PD reference, k2, seeds)
    "spacing": list(itertools.product([0.12, 0.18, 0.24], [10, 20, 40], ["vertical"], [0.0], [0])),
    # around the one that gave the paper's pattern in "spacing" (hips +-0.18 m, 10 N s/m)
    "fine": list(itertools.product([0.15, 0.18, 0.21], [7, 10, 14], ["vertical"], [0.0], [0, 1])),
    "gaits": list(itertools.product([0.18], [10, 14], ["vertical"], [0.07], [0, 1, 2, 3])),
    # the k2 = 0.07 runs above fall above 1.4 m/s: a weaker load feedback
    "k2": list(itertools.product([0.18], [14, 20], ["vertical"], [0.03, 0.05], [0, 1])),
    # the Fig. 2 body itself (10 N s/m) with the weakest load feedback
    "weak_k2": list(itertools.product([0.18], [10], ["vertical"], [0.01, 0.02], [0, 1])),
    # the widest hips lock more gently at k2 = 0 (1x 0.7 deg at 1.5 and 2.7 m/s): do they carry k2?
    "wide_k2": list(itertools.product([0.24], [10], ["vertical"], [0.05, 0.07], [0, 1])),
}
# The Fig. 2 body falls with k2 = 0.07 at 1.4-2.7 m/s: does a slower load signal (a first-order
# low-pass, feedback.load_filter_tau; a receptor or a Webots touch sensor need not pass 10-70 ms
# rebounds) carry it? Hips +-0.18 m, 10 N s/m, k2 = 0.07, seeds 0-1, tau 20 / 50 ms.
FILTERED = list(itertools.product([0.18], [10], ["vertical"], [0.07], [0, 1], [0.02, 0.05]))
GRIDS["filtered"] = FILTERED


def one(job: dict) -> dict:
    row = run_overrides([f"model.geometry.hip_x={job['hip_x']}", f"pd.hip_reference={job['ref']}",
                         f"pd.stance.length_kd={job['kd']}", f"feedback.k2={job['k2']}",
                         f"speed={job['target']}", f"seed={job['seed']}", "duration=20",
                         f"feedback.load_filter_tau={job.get('tau', 0.0)}"])
    row.update(job)
    return row


if __name__ == "__main__":
    args = study_args(GRIDS)
    jobs = [dict(hip_x=h, kd=kd, ref=ref, k2=k2, seed=seed, target=t, tau=(rest or (0.0,))[0])
            for h, kd, ref, k2, seed, *rest in GRIDS[args.grid] for t in (GAIT_SPEEDS if k2 else SPEEDS)]
    run_study(one, jobs, ["hip_x", "kd", "ref", "k2", "tau", "target"], args.csv)
