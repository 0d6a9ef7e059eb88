"""Study: the two body dimensions no study had moved, the hips' height and the foot's radius.

    python studies/body_height.py k2_0  [--csv F]   # k2 = 0, seed 0: the body rhythm (gap 1)
    python studies/body_height.py gaits [--csv F]   # k2 = 0.07, seeds 0-1: the gait bands (gaps 2-5)

The shipped body has its hips at the torso's centre-of-mass height (`Geometry.hip_z = 0`) and 1 cm
round feet, both choices the paper leaves open. With the torso's centre of mass above the hip
line (hip_z < 0, e.g. legs hung from the torso's underside at -0.03 m) the horizontal ground
forces act on a longer lever about the centre of mass, so braking and propulsion pitch the body
more, increasingly so with speed: a candidate for the paper's larger, once-per-stride pitch at
high speed without load feedback (Fig. 2). A larger foot rolls on touchdown, moving the centre
of pressure and smoothing the load the CPG feels. Each body is a `model.geometry` override.
"""
from __future__ import annotations

import itertools

from quick import job_row, run_study, study_args  # studies/ is the script's folder, hence on sys.path

SPEEDS = [0.23, 0.74, 1.08, 1.48, 1.85, 2.26, 2.7]
GAIT_SPEEDS = [0.23, 0.35, 0.74, 1.08, 1.2, 1.3, 1.4, 1.48, 1.85, 2.1, 2.4, 2.7]
BODIES = list(itertools.product([-0.06, -0.03, 0.0, 0.03], [0.01, 0.025]))   # (hip_z, foot_radius) m
GRIDS = {   # bodies, k2, seeds, target speeds
    "k2_0": (BODIES, 0.0, [0], SPEEDS),
    "gaits": (BODIES, 0.07, [0, 1], GAIT_SPEEDS),
}


def one(job: dict) -> dict:
    return job_row(job, [f"model.geometry.hip_z={job['hip_z']}", f"model.geometry.foot_radius={job['foot_radius']}"])


if __name__ == "__main__":
    args = study_args(GRIDS)
    bodies, k2, seeds, speeds = GRIDS[args.grid]
    jobs = [dict(hip_z=z, foot_radius=r, k2=k2, target=t, seed=s)
            for (z, r), t, s in itertools.product(bodies, speeds, seeds)]
    run_study(one, jobs, ["hip_z", "foot_radius", "target"], args.csv)
