"""Footfall order and diagonality from foot contacts alone (synthetic traces, no simulation)."""
import numpy as np
import pytest

from gaitsim.analysis.footfalls import FOOTFALL_ORDER, order_string, stride_footfalls, touchdowns
from tests.test_analysis import IDEAL, synthetic_swing


def contact_of(gait, **kw):
    """Feet on the ground except during their swing (equal swing times: feet land in swing order)."""
    t, swing = synthetic_swing(IDEAL[gait], **kw)
    return t, ~swing


@pytest.mark.parametrize("gait", list(IDEAL))
def test_each_gait_lands_in_the_order_its_name_implies(gait):
    t, contact = contact_of(gait)
    td = touchdowns(contact, t)
    orders = {stride_footfalls(td, t0, t0 + 0.6, 0.05)[0] for t0 in np.arange(1.0, 10.0, 0.6)}
    assert orders == {FOOTFALL_ORDER[gait]}


@pytest.mark.parametrize("gait,expected", [("trot", 0.5), ("LS-walk", 0.3), ("DS-walk", 0.7)])
def test_diagonality_is_hildebrands(gait, expected):
    """Fore touchdown after the ipsilateral hind one: 0.5 trot, < 0.5 lateral, > 0.5 diagonal sequence."""
    t, contact = contact_of(gait)
    td = touchdowns(contact, t)
    d = [stride_footfalls(td, t0, t0 + 0.6, 0.05)[1] for t0 in np.arange(1.0, 10.0, 0.6)]
    assert np.allclose(d, expected, atol=0.01)


def test_impact_bounces_are_not_touchdowns():
    t = np.arange(0, 2, 0.002)
    c = np.ones((len(t), 4), bool)
    c[(t >= 0.5) & (t < 0.65), 0] = False          # a 150 ms swing: lands at 0.65 s
    c[(t >= 0.67) & (t < 0.69), 0] = False         # then a 20 ms bounce
    td = touchdowns(c, t)
    assert np.allclose(td[0], [0.65]) and all(len(x) == 0 for x in td[1:])


def test_feet_landing_together_across_the_cycle_start_are_one_group():
    """RH landing just before LF (phase 0.98) belongs with LF, not at the end of the cycle."""
    assert order_string({"LF": 0.0, "RF": 0.5, "LH": 0.51, "RH": 0.98}, 0.05) == "(LF+RH)-(RF+LH)"
    assert order_string({"LF": 0.0, "RF": 0.47, "LH": 0.49, "RH": 0.92}, 0.05) == "LF-(RF+LH)-RH"
    assert order_string({"LF": 0.0, "RF": 0.5, "LH": 0.72, "RH": 0.22}, 0.05) == "LF-RH-RF-LH"


def test_a_missing_touchdown_gives_no_order():
    t, contact = contact_of("trot")
    contact[:, 2] = True                              # LH never lifts
    td = touchdowns(contact, t)
    order, diag = stride_footfalls(td, 1.0, 1.6, 0.05)
    assert order == "none" and np.isnan(diag)
