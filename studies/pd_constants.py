"""Study: the hip PD's fixed constants, one at a time (session 16; the swing hip never moved before, the hip
damping only in gap 1's probe of 0.2-0.5 N m s/rad).

    python studies/pd_constants.py swing_hip [--csv F]    # swing target 1.0 / 1.15 / 1.45 rad, gain 5 / 10 N m/rad
    python studies/pd_constants.py hip_damping [--csv F]  # stance and swing hip damping 0.5 / 2 N m s/rad
    python studies/pd_constants.py stance_kd_map [--csv F]  # stance hip damping 0.5 / 0.7 over twelve speeds

The swing hip drives the swinging leg forward towards 1.312 rad (75 deg) with 7.6 N m/rad (`[supp?]`, fixed
at every speed; not one of the paper's seven speed parameters). How far forward a leg swings sets where its
foot lands, so these set the touchdown angle, the stride and perhaps the posture the tilt rule reads.
The hip damping (1 N m s/rad in both phases, `[supp?]`) is what turns the stance hip's torque forward at the
end of the medium trot's stance, where the feet are dragged (docs/analysis.md). swing_hip and hip_damping:
k2 = 0.07 and 0, seeds 0-2, at 0.23, 1.08, 1.55 and 2.7 m/s. Rows as in cpg_constants.py: each setting's gaits by seed and medians.
"""
from __future__ import annotations

from quick import run_grid_study

SETTINGS = ["shipped", "pd.swing.hip_target=1.0", "pd.swing.hip_target=1.15", "pd.swing.hip_target=1.45",
            "pd.swing.hip_kp=5", "pd.swing.hip_kp=10"]
GRIDS = {   # settings, k2 values, seeds, target speeds
    "swing_hip": (SETTINGS, [0.07, 0.0], [0, 1, 2], [0.23, 1.08, 1.55, 2.7]),
    "hip_damping": (["pd.stance.hip_kd=0.5", "pd.stance.hip_kd=2.0", "pd.swing.hip_kd=0.5", "pd.swing.hip_kd=2.0"],
                    [0.07, 0.0], [0, 1, 2], [0.23, 1.08, 1.55, 2.7]),
    # a less damped stance hip speeds every point up (x1.6-2): the gaits over paper.yaml's twelve targets
    "stance_kd_map": (["pd.stance.hip_kd=0.5", "pd.stance.hip_kd=0.7"], [0.07, 0.0], [0, 1],
                      [0.23, 0.35, 0.46, 0.74, 1.08, 1.3, 1.55, 1.6, 1.65, 1.85, 2.4, 2.7]),
}


if __name__ == "__main__":
    run_grid_study(GRIDS)
