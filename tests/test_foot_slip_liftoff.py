"""studies/foot_slip.py liftoff: how long before its CPG turns to swing a foot leaves the ground."""
import sys

import numpy as np

from tests.conftest import ROOT

sys.path.insert(0, str(ROOT / "studies"))
import foot_slip  # noqa: E402

DT, PERIOD, STANCE = 0.0005, 0.4, 0.24   # s


def _traces(leads, bounce=0.02):
    """Four legs trotting in a 0.4 s stride, each CPG in stance for 0.24 s; leg j's foot leaves the ground
    leads[j] s before its swing onset and lands at its swing end, then bounces off for ``bounce`` s after
    10 ms of contact (an impact rebound, shorter than footfalls.MIN_AIR, so not a lift-off)."""
    t = np.arange(0.0, 12.0, DT)
    swing = np.zeros((len(t), 4), bool)
    contact = np.zeros((len(t), 4), bool)
    for j, lead in enumerate(leads):
        phase = ((t - 0.5 * PERIOD * (j in (1, 2))) % PERIOD)
        swing[:, j] = phase >= STANCE
        contact[:, j] = phase < STANCE - lead
        contact[(phase >= 0.01) & (phase < 0.01 + bounce), j] = False
    length = np.full((len(t), 4), 0.19)
    return {"time": t, "legs/swing": swing, "legs/contact": contact, "legs/length": length}


def test_the_lead_is_the_feet_leaving_before_the_swing_and_rebounds_do_not_end_a_stance():
    d = foot_slip.liftoff_leads(_traces([0.0, 0.03, 0.0, 0.03]))
    strides = (12.0 - foot_slip.WARMUP) / PERIOD
    for leg, lead in enumerate([0.0, 0.03, 0.0, 0.03]):
        x = d[d.leg == leg]
        assert abs(len(x) - strides) <= 1          # one lift-off per stride, none at the rebound
        assert np.allclose(x.lead, lead, atol=DT)
        assert np.allclose(x.duration, STANCE - lead, atol=2 * DT)   # the rebound is filled: stance from landing


def test_feet_the_cpg_lifts_have_zero_lead_and_only_stances_ending_after_t_from_count():
    """Feet still down when their CPG swings have lead 0; ``t_from`` drops the stances that end before it."""
    tr = _traces([0.0, 0.0, 0.0, 0.0])
    d = foot_slip.liftoff_leads(tr, t_from=11.0)
    assert 4 * 2 <= len(d) <= 4 * 3 + 4                # 1 s of 0.4 s strides, four legs
    assert (d.lead.abs() <= DT).all()
    assert (d.duration > 0.2).all()
