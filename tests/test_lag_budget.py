"""studies/lag_budget.py: a lag's stride-to-stride change split exactly into its swing and stance terms."""
import sys

import numpy as np

from tests.conftest import ROOT

sys.path.insert(0, str(ROOT / "studies"))
import lag_budget  # noqa: E402


def _swings(legs, period=0.5, seconds=12.0, dt=0.0005):
    """Swing flags from per-leg lists of (onset phase, swing length) per stride (the last entry repeats)."""
    t = np.arange(0, seconds, dt)
    swing = np.zeros((len(t), 4), bool)
    n = int(seconds / period) + 1
    for j, plan in enumerate(legs):
        for k in range(-1, n):
            ph, sw = plan(k)
            t0 = (k + ph) * period
            swing[(t >= t0) & (t < t0 + sw * period), j] = True
    return {"time": t, "legs/swing": swing}


def test_a_split_grown_by_a_shorter_fore_stance_is_booked_to_the_stance():
    """Pair 1 (RF, LH): RF's onset moves 0.01 stride earlier each stride for 6 strides (from the second) with both swings 0.3
    long, so its stance shortens by 0.01 a stride: the lag grows by 0.01 a stride, all of it the stance term's; the
    swing term is zero. Pair 2 stays in phase: both terms zero."""
    def rf(k):
        return 0.5 - 0.01 * min(max(k - 1, 0), 6), 0.3
    tr = _swings([lambda k: (0.0, 0.3), rf, lambda k: (0.5, 0.3), lambda k: (0.0, 0.3)])
    rows = lag_budget.pair_budget(tr, t_from=0.0)
    p1 = [r for r in rows if r["pair"] == "pair1"]
    growing = [r for r in p1 if r["next_lag"] - r["lag"] > 0.005]
    assert len(growing) == 6
    for r in growing:
        assert abs(r["stance"] - 0.01) < 0.003 and abs(r["swing"]) < 0.003
    for r in rows:   # the identity the study rests on: the two terms are the lag's change
        assert abs(r["check"]) < 1e-9
    assert all(abs(r["stance"]) < 0.003 and abs(r["swing"]) < 0.003 for r in rows if r["pair"] == "pair2")


def test_a_longer_hind_swing_and_the_shorter_stance_after_it_cancel():
    """LH's swing 0.02 stride longer for one stride, its next onset on schedule: it lands 0.02 later, so the swing
    term is +0.02 and the shorter hind stance after it takes the same off (-0.02): the lag does not change."""
    def lh(k):
        return 0.55, 0.32 if k == 4 else 0.3
    tr = _swings([lambda k: (0.0, 0.3), lambda k: (0.5, 0.3), lh, lambda k: (0.0, 0.3)])
    rows = [r for r in lag_budget.pair_budget(tr, t_from=0.4) if r["pair"] == "pair1"]
    long_swing = [r for r in rows if abs(r["swing"] - 0.02) < 0.003]
    assert len(long_swing) == 1
    r = long_swing[0]
    assert abs(r["stance"] + 0.02) < 0.003 and abs(r["next_lag"] - r["lag"]) < 0.003


def _linear_hips(starts, rates, time):
    """Hip angle traces (T x 4) rising linearly from ``starts`` at t = 0 at ``rates`` (rad/s)."""
    return np.stack([s + r * time for s, r in zip(starts, rates)], axis=1)


def test_a_hind_leg_lifting_off_further_forward_has_the_shorter_swing_and_it_is_the_lift_off_part():
    """Fore (RF) and hind (LH) hips sweep forward at the same 10 rad/s and the CPG ends both swings at the same angle
    (+0.5 rad), but LH lifts off 0.05 rad further forward: its swing is 5 ms shorter, -0.01 of a 0.5 s stride, and all
    of it is booked to the lift-off angle (none to the swing end or the rate)."""
    t = np.arange(0.0, 1.0, 0.0005)
    hip = _linear_hips([0.0, -1.5, -1.45, 0.0], [0.0, 10.0, 10.0, 0.0], t)   # RF, LH at -0.5 / -0.45 rad at t = 0.1
    parts = lag_budget.swing_parts(hip, t, (1, 2), (0.1, 0.1), (0.2, 0.195), period=0.5)
    assert abs(parts["lift_off"] + 0.01) < 1e-9
    assert abs(parts["swing_end"]) < 1e-9 and abs(parts["rate"]) < 1e-9
    assert abs(parts["lift_off_angle"] - 0.05) < 1e-9 and abs(parts["swing_end_angle"]) < 1e-9


def test_the_swing_parts_add_up_to_the_swing_term_and_a_slower_hind_sweep_is_the_rate_part():
    """Any lift-offs, ends and rates: the three parts add up to (T_h - T_f) / period exactly. Same angles, the hind hip
    at 8 instead of 10 rad/s: a longer hind swing, all of it the rate's."""
    t = np.arange(0.0, 1.0, 0.0005)
    rng = np.random.default_rng(0)
    for _ in range(20):
        rates = rng.uniform(5.0, 15.0, 4)
        hip = _linear_hips(rng.uniform(-1.0, -0.5, 4), rates, t)
        lifts, ends = rng.uniform(0.05, 0.1, 2), rng.uniform(0.2, 0.3, 2)
        p = lag_budget.swing_parts(hip, t, (0, 3), tuple(lifts), tuple(ends), period=0.4)
        swing = ((ends[1] - lifts[1]) - (ends[0] - lifts[0])) / 0.4
        assert abs(p["lift_off"] + p["swing_end"] + p["rate"] - swing) < 1e-9
    hip = _linear_hips([0.0, -1.5, -1.3, 0.0], [0.0, 10.0, 8.0, 0.0], t)    # both at -0.5 rad at t = 0.1
    p = lag_budget.swing_parts(hip, t, (1, 2), (0.1, 0.1), (0.2, 0.225), period=0.5)   # both end at +0.5 rad
    assert abs(p["rate"] - 0.05) < 1e-9 and abs(p["lift_off"]) < 1e-9 and abs(p["swing_end"]) < 1e-9


def test_the_budget_carries_the_swing_parts_when_the_hip_angles_are_recorded():
    """pair_budget on swings with hip angles: every stride's parts add up to its swing term."""
    tr = _swings([lambda k: (0.0, 0.3), lambda k: (0.5, 0.3), lambda k: (0.55, 0.32), lambda k: (0.0, 0.3)])
    t = tr["time"]
    tr["legs/hip_angle"] = np.stack([np.sin(2 * np.pi * t / 0.5 + j) for j in range(4)], axis=1)
    rows = [r for r in lag_budget.pair_budget(tr, t_from=0.4) if "lift_off" in r]
    assert len(rows) > 10
    for r in rows:
        assert abs(r["lift_off"] + r["swing_end"] + r["rate"] - r["swing"]) < 1e-9
