"""Study: stronger CPG couplings (a, b) with the top of the speed path re-tuned for them.

    python studies/strong_coupling.py top  [--csv F]   # a = -0.7, b = -1.0: the tonic input s at the top points
    python studies/strong_coupling.py legs [--csv F]   # ... and the top points' swing and stance legs
    python studies/strong_coupling.py swing [--csv F]  # ... a shorter swing leg from the 1.85 m/s point
    python studies/strong_coupling.py clean [--csv F]  # whole top paths (points 5-7), 1.48-2.7 m/s
    python studies/strong_coupling.py clean2 [--csv F] # ... around the best of `clean`
    python studies/strong_coupling.py clean3 [--csv F] # ... point 7 of the best of `clean2`
    python studies/strong_coupling.py best [--csv F]   # the best two, 1.48-2.7 m/s
    python studies/strong_coupling.py k2_0 [--csv F]   # the best paths with k2 = 0 (seed 0): trot everywhere?
    python studies/strong_coupling.py hips [--csv F]   # cand3 on hips +-0.11 / 0.115 m
    python studies/strong_coupling.py top_u [--csv F]  # cand3 with a weaker top point (unusual canters?)

`studies/cpg_constants.py strong_band` found that a stronger contralateral and ipsilateral inhibition
(a = -0.7, b = -1.0 instead of the recovered -0.3, -0.8) holds the trot to 1.55 m/s and puts steady L-
and R-canters at 1.64-1.94 m/s (11 of 12 episodes), but trots again above them: the shipped top of
the speed path (s 1.71 -> 1.45 above 1.85 m/s, a stiffer stance leg, a shorter swing leg) was chosen
for the recovered couplings. A lower s makes the load feedback relatively stronger, which kept the
gallop at the top before (docs/modelling-choices.md); here it is lowered further at the two top points.
"""
from __future__ import annotations

import itertools

from quick import job_row, run_study, study_args  # studies/ is the script's folder, hence on sys.path

COUPLING = ["cpg.a=-0.7", "cpg.b=-1.0"]


def _top(w, s, k, hip=None):
    """Points 5-7 (1.85, 2.26, 2.7 m/s; the points below stay as shipped): swing lengths w, tonic inputs s,
    stance leg stiffnesses k; hip: {point: (target, kp)}."""
    pts = {i: dict(swing_length_target=w[n], s=s[n], stance_length_kp=k[n]) for n, i in enumerate((5, 6, 7))}
    for i, (t, kp) in (hip or {}).items():
        pts[i].update(stance_hip_target=t, stance_hip_kp=kp)
    return pts


SHIPPED_SWING, SHIPPED_STANCE = (0.117, 0.106, 0.095), (1500, 2000, 2500)   # points 5-7 as shipped
TOP_S = {"shipped": (1.45, 1.45), "1.3": (1.3, 1.3), "1.3-1.15": (1.3, 1.15), "1.15-1.0": (1.15, 1.0)}
TOPS = {f"s{n}": _top(SHIPPED_SWING, (1.71, *s67), SHIPPED_STANCE) for n, s67 in TOP_S.items()}
TOP_SPEEDS = [1.85, 2.0, 2.1, 2.26, 2.4, 2.55, 2.7]
COUPLINGS = {"a-0.7b-1.0": COUPLING, "a-0.6b-1.0": ["cpg.a=-0.6", "cpg.b=-1.0"], "a-0.6b-0.9": ["cpg.a=-0.6", "cpg.b=-0.9"]}
GRIDS = {   # (top path, coupling) pairs, k2, seeds, target speeds
    "top": ([(f"s{n}", "a-0.7b-1.0") for n in TOP_S], 0.07, [0, 1, 2, 3], TOP_SPEEDS),
}

# the shortened swing leg weakened the top gallop's splits into unusual canters before (gap 3): keep it
# at 0.117 m, and/or the stance leg at 1500 N/m, at the two top points
SWING = {"shipped": SHIPPED_SWING, "0.117": (0.117, 0.117, 0.117)}
STANCE = {"shipped": SHIPPED_STANCE, "1500": (1500, 1500, 1500)}
LEGS = [(n, w, k) for n in ["1.3-1.15", "1.15-1.0"] for w in SWING for k in STANCE if (w, k) != ("shipped", "shipped")]
TOPS.update({f"s{n}-swing{w}-stance{k}": _top(SWING[w], (1.71, *TOP_S[n]), STANCE[k]) for n, w, k in LEGS})
GRIDS["legs"] = ([(f"s{n}-swing{w}-stance{k}", "a-0.7b-1.0") for n, w, k in LEGS], 0.07, [0, 1, 2, 3], TOP_SPEEDS)

# the canters at 1.78 m/s of (1.15-1.0, 0.117, shipped) scuff a hind foot early in its swing (a 10 ms contact
# 90 ms before its touchdown): a swing leg shortened from the 1.85 m/s point instead
SWING3 = {"0.117": (0.117, 0.117, 0.117), "0.110": (0.110, 0.110, 0.110), "0.110-0.100": (0.110, 0.106, 0.100)}
TOPS.update({f"s{n}-swing5-7:{w}": _top(SWING3[w], (1.71, *TOP_S[n]), SHIPPED_STANCE)
             for n in ["1.3-1.15", "1.15-1.0"] for w in SWING3})
GRIDS["swing"] = ([(f"s{n}-swing5-7:{w}", "a-0.7b-1.0") for n in ["1.3-1.15", "1.15-1.0"] for w in SWING3], 0.07,
                  [0, 1, 2, 3], [1.6, 1.7, 1.85, 2.0, 2.26, 2.55, 2.7])


# Whole top paths. A swing leg 0.117 m at point 5
# scuffs the 1.78 m/s canters; 0.113-0.115 m trot there, 0.110 / 0.108 m canter cleanly but the top then
# trots or splits into unusual canters; a LONGER swing leg (0.120 m, monotonic upwards from 0.117) also
# canters cleanly at 1.78 m/s (trots at 1.64), and with s 1.0 at points 6-7 gallops at 1.95-2.7 m/s.
TOPS.update({
    "w120-s1.0": _top((0.120, 0.120, 0.120), (1.71, 1.0, 1.0), (1500, 2000, 2500)),
    "w120-s1.0-k3000": _top((0.120, 0.120, 0.120), (1.71, 1.0, 1.0), (1500, 2000, 3000)),
    "w120-s1.0-0.9": _top((0.120, 0.120, 0.120), (1.71, 1.0, 0.9), (1500, 2000, 2500)),
    "w120-s1.15-1.0": _top((0.120, 0.120, 0.120), (1.71, 1.15, 1.0), (1500, 2000, 2500)),
    "w110-s1.0": _top((0.110, 0.110, 0.110), (1.71, 1.0, 1.0), (1500, 2000, 2500)),
})
ALL_SPEEDS = [1.48, 1.6, 1.7, 1.85, 2.0, 2.1, 2.26, 2.4, 2.55, 2.7]
# (top path, coupling) pairs
GRIDS["clean"] = ([(t, "a-0.7b-1.0") for t in ["w120-s1.0", "w120-s1.0-k3000", "w110-s1.0"]]
                  + [("w120-s1.0", c) for c in ["a-0.6b-1.0", "a-0.6b-0.9"]], 0.07, [0, 1, 2, 3], ALL_SPEEDS)

# around w120-s1.0 (trots / canters at 2.1 m/s, between points 5 and 6): points 6-7 only, so the targets
# from 2.0 m/s on (1.48-1.85 m/s depend on points 4-5 alone and are those of `clean`)
W120 = (0.120, 0.120, 0.120)
TOPS.update({
    "w120-s1.0-k1750": _top(W120, (1.71, 1.0, 1.0), (1500, 1750, 2500)),
    "w120-s1.0-k1750-2000": _top(W120, (1.71, 1.0, 1.0), (1500, 1750, 2000)),
    "w120-s0.9": _top(W120, (1.71, 0.9, 0.9), (1500, 2000, 2500)),
    "w120-s0.9-k1750": _top(W120, (1.71, 0.9, 0.9), (1500, 1750, 2500)),
    "w120-s1.0-0.9-k1750-2000": _top(W120, (1.71, 1.0, 0.9), (1500, 1750, 2000)),
    "w120-s0.9-1.0": _top(W120, (1.71, 0.9, 0.9), (1500, 2000, 3000)),
    "w120-s1.0-hip": _top(W120, (1.71, 1.0, 1.0), (1500, 2000, 2500), {6: (-1.05, 16.0), 7: (-1.10, 19.0)}),
    "w120-125-s1.0": _top((0.120, 0.125, 0.125), (1.71, 1.0, 1.0), (1500, 2000, 2500)),
})
GRIDS["clean2"] = ([(t, "a-0.7b-1.0") for t in ["w120-s1.0-k1750", "w120-s1.0-k1750-2000", "w120-s0.9", "w120-s0.9-k1750",
                                               "w120-s1.0-0.9-k1750-2000", "w120-s0.9-1.0", "w120-s1.0-hip",
                                               "w120-125-s1.0"]],
                   0.07, [0, 1, 2, 3], [2.0, 2.1, 2.26, 2.4, 2.55, 2.7])

# w120-s1.0-0.9-k1750-2000 gallops 3-4/4 at 2.0-2.55 m/s but splits into unusual canters at 2.7: point 7
# only (targets above point 6, 2.26 m/s)
P7 = {"s1.0-k2250": (1.0, 2250), "s1.0-k2500": (1.0, 2500), "s0.95-k2000": (0.95, 2000), "s0.95-k2250": (0.95, 2250),
      "s0.95-k2500": (0.95, 2500), "s0.9-k2500": (0.9, 2500), "s1.0-k3000": (1.0, 3000)}
TOPS.update({f"w120-s1.0-k1750-p7:{n}": _top(W120, (1.71, 1.0, s7), (1500, 1750, k7)) for n, (s7, k7) in P7.items()})
GRIDS["clean3"] = ([(f"w120-s1.0-k1750-p7:{n}", "a-0.7b-1.0") for n in P7], 0.07, [0, 1, 2, 3], [2.4, 2.55, 2.7])

# the best two (gallops >= 3/4 seeds at every target 2.0-2.7 m/s) without load feedback: trot everywhere?
BEST = ["w120-s1.0-k1750-p7:s1.0-k2250", "w120-s1.0-k1750-p7:s1.0-k3000"]
GRIDS["best"] = ([(t, "a-0.7b-1.0") for t in BEST], 0.07, [0, 1, 2, 3], ALL_SPEEDS)   # the whole band at once
GRIDS["k2_0"] = ([(t, "a-0.7b-1.0") for t in BEST], 0.0, [0], [0.23, 0.74, 1.08, 1.48, 1.85, 2.26, 2.7])

# cand3 (BEST[1]) gallops to the top: a weaker top point (a higher s, as on the shipped path, where the
# unusual canters sit where the gallop closes back towards a trot) for unusual canters there
P7U = {f"s{s7}-k{k7}": (s7, k7) for s7 in (1.05, 1.1, 1.15, 1.2) for k7 in (2500, 3000)}
TOPS.update({f"w120-s1.0-k1750-p7:{n}": _top(W120, (1.71, 1.0, s7), (1500, 1750, k7)) for n, (s7, k7) in P7U.items()})
GRIDS["top_u"] = ([(f"w120-s1.0-k1750-p7:{n}", "a-0.7b-1.0") for n in P7U], 0.07, [0, 1, 2, 3], [2.26, 2.4, 2.55, 2.7])

# cand3 (BEST[1]) has few unusual canters; narrower hips moved them down on the shipped model (gap 3)
COUPLINGS.update({f"a-0.7b-1.0-hips{h}": COUPLING + [f"model.geometry.hip_x={h}"] for h in (0.11, 0.115)})
GRIDS["hips"] = ([(BEST[1], f"a-0.7b-1.0-hips{h}") for h in (0.11, 0.115)], 0.07, [0, 1, 2, 3],
                 [0.23, 1.08, 1.6, 1.85, 2.1, 2.4, 2.7])


def one(job: dict) -> dict:
    ov = [f"speed_map.{i}.{k}={v}" for i, p in TOPS[job["top"]].items() for k, v in p.items()]
    return job_row(job, COUPLINGS[job["coupling"]] + ov)


if __name__ == "__main__":
    args = study_args(GRIDS)
    paths, k2, seeds, speeds = GRIDS[args.grid]
    jobs = [dict(top=p, coupling=c, k2=k2, target=t, seed=s) for (p, c), t, s in itertools.product(paths, speeds, seeds)]
    run_study(one, jobs, ["top", "coupling", "target"], args.csv)
