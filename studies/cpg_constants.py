"""Study: the CPG's fixed constants, one at a time (none had been moved before).

    python studies/cpg_constants.py gaits [--csv F]   # k2 = 0.07, seeds 0-1, twelve speeds
    python studies/cpg_constants.py k2_0  [--csv F]   # k2 = 0, seed 0: does it still trot everywhere?
    python studies/cpg_constants.py weak_k2_0 | weak | weak_top | stiff_top  # weaker couplings: a 1:1 body rhythm without feedback?
    python studies/cpg_constants.py theta0 | theta0_k2_0 | theta0_slow | k1_theta0  # the hip feedback's reference angle

The Matsuoka constants (Ta, beta, the coupling weights a, b) and the hip-angle feedback gain k1 are
`[supp?]` values, copied by a third party, and fixed at every speed. A split of a diagonal pair is
a contest between the load feedback (-k2 x load into the flexor), which the body tilt makes unequal
within the pair, and what holds the pair together: the hip-angle feedback (k1) that times each
leg's swing by its own angle, and the coupling (a contralateral, b ipsilateral) that locks the pair
to the other legs. A stronger hold should need a larger tilt, i.e. a higher speed, to split: the
lever gap 2 (canters and gallops at lower speeds than the paper's) asks for, with the speed path,
body and k2 as shipped.
"""
from __future__ import annotations

from quick import run_grid_study  # studies/ is the script's folder, hence on sys.path

SETTINGS = ["shipped", "feedback.k1=2", "feedback.k1=4", "feedback.k1=5",
            "cpg.a=-0.2", "cpg.a=-0.5", "cpg.b=-0.6", "cpg.b=-1.0",
            "cpg.ta=0.4", "cpg.ta=0.8", "cpg.beta=2.5", "cpg.beta=3.5"]
SPEEDS = [0.23, 0.35, 0.74, 1.08, 1.2, 1.3, 1.4, 1.48, 1.85, 2.1, 2.4, 2.7]
# the stronger holds that moved the trot's upper edge up (gaits grid), around that edge, and combined
STRONGER = ["shipped", "cpg.a=-0.4", "cpg.a=-0.5", "cpg.b=-1.0", "cpg.a=-0.4 cpg.b=-0.9", "cpg.a=-0.5 cpg.b=-1.0",
            "cpg.ta=0.8"]
GRIDS = {   # settings, k2 (one or a list), seeds, target speeds
    "gaits": (SETTINGS, 0.07, [0, 1], SPEEDS),
    "k1": (["feedback.k1=2.5", "feedback.k1=3.5"], 0.07, [0, 1], SPEEDS),
    # k1 below 3 walks LS at trotting speeds (nose-up), a forward-leaning body DS (nose-down): together?
    "k1_lean": ([f"feedback.k1={k} model.geometry.com_x={c}" for k in (2.5, 2.75) for c in (0.001, 0.002, 0.003)],
                0.07, [0, 1], SPEEDS),
    # the couplings leave the trot's mean posture alone (studies/mean_tilt.py): much stronger ones
    "strong": (["cpg.a=-0.7", "cpg.a=-1.0", "cpg.a=-0.7 cpg.b=-1.2", "cpg.a=-1.0 cpg.b=-1.2"], 0.07, [0, 1], SPEEDS),
    "strong_band": (["cpg.a=-0.6 cpg.b=-1.0", "cpg.a=-0.7 cpg.b=-1.0", "cpg.a=-0.7 cpg.b=-1.2", "cpg.a=-0.8 cpg.b=-1.2"],
                    0.07, [0, 1, 2, 3], [1.3, 1.48, 1.6, 1.7, 1.85, 2.0, 2.1, 2.26, 2.4, 2.55, 2.7]),
    "strong_k2_0": (["cpg.a=-0.7", "cpg.a=-1.0", "cpg.a=-0.6 cpg.b=-1.0", "cpg.a=-0.7 cpg.b=-1.0", "cpg.a=-0.7 cpg.b=-1.2",
                     "cpg.a=-0.8 cpg.b=-1.2", "cpg.a=-1.0 cpg.b=-1.2"], 0.0, [0], [0.23, 0.74, 1.08, 1.48, 1.85, 2.26, 2.7]),
    # a stronger hold with a stronger feedback (the recovered k2 is 0.08), on the shipped speed path
    "strong_k2": (["cpg.a=-0.7 cpg.b=-1.0"], [0.08, 0.09, 0.10], [0, 1],
                  [0.23, 0.35, 0.74, 1.08, 1.3, 1.48, 1.6, 1.7, 1.85, 2.0, 2.26, 2.4, 2.55, 2.7]),
    # a = -0.5 makes canters common but its gallops land as canters: a weaker ipsilateral hold with it
    "a05_b": (["cpg.a=-0.5 cpg.b=-0.6", "cpg.a=-0.5 cpg.b=-0.7"], 0.07, [0, 1, 2, 3], [1.55, 1.65, 1.85, 2.1, 2.4, 2.7]),
    # a = -0.4 (cand5 of docs/reproduction.md) against the shipped -0.3 on held-out initial states
    "a04_held_out": (["cpg.a=-0.3", "cpg.a=-0.4"], 0.07, list(range(12, 30)), [1.4, 1.55, 1.6, 1.65, 2.7]),
    "band": (STRONGER, 0.07, [0, 1, 2, 3], [1.4, 1.48, 1.6, 1.7, 1.85, 2.0, 2.1]),
    # weaker couplings free the two pairs' timing (session 16, gap 1): a 1:1 body rhythm without feedback?
    "weak_k2_0": (["shipped", "cpg.a=-0.2 cpg.b=-0.8", "cpg.a=-0.1 cpg.b=-0.8", "cpg.a=-0.1 cpg.b=-0.5", "cpg.a=-0.1 cpg.b=-0.3"],
                  0.0, [0, 1, 2], [0.23, 0.74, 1.08, 1.3, 1.48, 1.85, 2.26, 2.7]),
    "weak": (["cpg.a=-0.1 cpg.b=-0.8", "cpg.a=-0.1 cpg.b=-0.3"], 0.07, [0, 1], SPEEDS),
    # ... and a stiffer stance leg at the two top points, to move that resonance to the top
    "weak_top": ([f"cpg.a={a} speed_map.6.stance_length_kp={k} speed_map.7.stance_length_kp={k}"
                  for a in (-0.4, -0.1) for k in (2500, 3500, 5000, 7000)], 0.0, [0], [2.26, 2.7]),
    # the shipped couplings with the top point's stance leg alone stiffer (the pitch resonance moved to the top?)
    "stiff_top": ([f"speed_map.7.stance_length_kp={k}" for k in (2500, 5000, 7000, 9000, 11000)], [0.0, 0.07],
                  [0, 1, 2, 3], [2.4, 2.7]),
    # the hip feedback's reference angle theta0 (recovered -0.262 rad): a leg swept behind it is pushed into
    # swing, so it sets how far back the stance goes, and with it the slow posture (session 16, gap 4)
    "theta0": ([f"feedback.theta0={t}" for t in (-0.10, -0.18, -0.262, -0.35)], 0.07, [0, 1, 2], [0.23, 1.08, 1.55, 2.7]),
    "theta0_k2_0": ([f"feedback.theta0={t}" for t in (-0.10, -0.18, -0.262, -0.35)], 0.0, [0], [0.23, 1.08, 1.55, 2.7]),
    "theta0_slow": ([f"feedback.theta0={t}" for t in (-0.30, -0.35, -0.40, -0.45, -0.50)], [0.07, 0.0], list(range(6)),
                    [0.23]),
    # a smaller k1 runs the trot nose-up, a more negative theta0 nose-down: together, a stronger DS-walk and a level trot?
    "k1_theta0": ([f"feedback.k1={k} feedback.theta0={t}" for k in (2.5, 2.75, 3.0) for t in (-0.262, -0.32, -0.38)],
                  0.07, [0, 1, 2, 3], [0.23, 1.08, 1.55, 2.7]),
    "k2_0": (SETTINGS + ["feedback.k1=2.5", "feedback.k1=3.5"], 0.0, [0], [0.23, 0.74, 1.08, 1.48, 1.85, 2.26, 2.7]),
}


if __name__ == "__main__":
    run_grid_study(GRIDS)
