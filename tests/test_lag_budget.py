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
