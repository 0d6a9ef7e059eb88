"""Footfall order and diagonality from foot contacts alone (synthetic traces, no simulation)."""
import numpy as np
import pytest

from gaitsim.analysis.footfalls import (FOOTFALL_ORDER, MIN_AIR, circular_mean, footfall_gait, order_string,
                                        stride_footfalls, touchdowns)
from tests.test_analysis import IDEAL, synthetic_swing


def contact_of(phases, **kw):
    """Feet on the ground except during their swing (equal swing times: feet land in swing order)."""
    t, swing = synthetic_swing(phases, **kw)
    return t, ~swing


def feet(phases):
    t, contact = contact_of(phases)
    td = touchdowns(contact, t)
    return [stride_footfalls(td, t0, t0 + 0.6, 0.05) for t0 in np.arange(1.0, 10.0, 0.6)]


@pytest.mark.parametrize("gait", list(IDEAL))
def test_each_gait_lands_in_the_order_its_name_implies(gait):
    orders = {o for o, _, _ in feet(IDEAL[gait])}
    assert orders == {FOOTFALL_ORDER[gait]}
    assert footfall_gait(FOOTFALL_ORDER[gait]) == gait


@pytest.mark.parametrize("gait,left,right", [
    ("trot", 0.5, 0.5), ("LS-walk", 0.3, 0.3), ("DS-walk", 0.7, 0.7),
    ("R-canter", 0.3, 0.5), ("U-canter-2", 0.5, 0.7), ("RT-gallop", 0.3, 0.7)])
def test_diagonality_is_hildebrands_on_each_side(gait, left, right):
    """Fore touchdown after the ipsilateral hind one: 0.5 trot, < 0.5 lateral, > 0.5 diagonal sequence."""
    d = np.array([(l, r) for _, l, r in feet(IDEAL[gait])])
    assert np.allclose(d[:, 0], left, atol=0.01) and np.allclose(d[:, 1], right, atol=0.01)


def test_a_pace_has_diagonality_near_zero_not_a_trots_half():
    """LF and LH land together: diagonality 0 (= 1 on the circle), however the sides are averaged."""
    for lh in (-0.01, 0.0, 0.01):
        both = [x for _, l, r in feet((0, 0.5, lh, 0.5 + lh)) for x in (l, r)]
        m = circular_mean(both)
        assert min(m, 1 - m) < 0.02, (lh, m)
    assert footfall_gait(feet((0, 0.5, 0.0, 0.5))[0][0]) == "other"   # (LF+LH)-(RF+RH) is no paper gait


def test_impact_bounces_are_not_touchdowns():
    t = np.arange(0, 2, 0.002)
    c = np.ones((len(t), 4), bool)
    c[(t >= 0.5) & (t < 0.65), 0] = False          # a 150 ms swing: lands at 0.65 s
    c[(t >= 0.67) & (t < 0.69), 0] = False         # then a 20 ms bounce
    c[(t >= 0.80) & (t < 0.86), 0] = False         # and a 60 ms one
    c[(t >= 1.00) & (t < 1.09), 1] = False         # RF: a 90 ms swing counts
    td = touchdowns(c, t)
    assert np.allclose(td[0], [0.65]) and np.allclose(td[1], [1.09]) and len(td[2]) == len(td[3]) == 0
    assert 0.06 < MIN_AIR < 0.09


def test_feet_landing_together_across_the_cycle_start_are_one_group():
    """RH landing just before LF (phase 0.98) belongs with LF, not at the end of the cycle."""
    assert order_string({"LF": 0.0, "RF": 0.5, "LH": 0.51, "RH": 0.98}, 0.05) == "(LF+RH)-(RF+LH)"
    assert order_string({"LF": 0.0, "RF": 0.47, "LH": 0.49, "RH": 0.92}, 0.05) == "LF-(RF+LH)-RH"
    assert order_string({"LF": 0.0, "RF": 0.5, "LH": 0.72, "RH": 0.22}, 0.05) == "LF-RH-RF-LH"


def test_a_missing_or_doubled_touchdown_gives_no_order():
    t, contact = contact_of(IDEAL["trot"])
    contact[:, 2] = True                              # LH never lifts
    order, left, right = stride_footfalls(touchdowns(contact, t), 1.0, 1.6, 0.05)
    assert order == "none" and np.isnan(left) and np.isnan(right)
    t, contact = contact_of(IDEAL["trot"])
    i = np.flatnonzero(contact[:, 1] & (t > 1.75))[0]  # RF: an extra 100 ms air in the middle of a stance
    contact[i:i + 50, 1] = False
    td = touchdowns(contact, t)
    doubled = [stride_footfalls(td, t0, t0 + 0.6, 0.05)[0] for t0 in np.arange(1.0, 3.0, 0.6)]
    assert "none" in doubled and doubled.count("(LF+RH)-(RF+LH)") >= 2


def test_the_timeline_gives_each_strides_footfall_order(tmp_path):
    """A short trot: every stride of `classify --timeline` carries its footfall order."""
    from gaitsim import load_config, run_episode
    from gaitsim.analysis import gait_timeline
    from tests.conftest import ROOT
    r = run_episode(load_config(ROOT / "configs" / "trot.yaml", ["duration=6", "initial.startup=2"]))
    tl = gait_timeline(r.traces, r.attrs())
    assert len(tl) >= 10
    assert {s["footfall_order"] for s in tl[:-1]} == {FOOTFALL_ORDER["trot"]}


def test_the_timeline_gives_each_strides_tilts_as_the_episode_does():
    """The timeline's per-stride tilts are the ones the episode's tilt (and the 3x3 table) is the mode of."""
    from collections import Counter

    from gaitsim import load_config, run_episode
    from gaitsim.analysis import gait_timeline, summarize
    from tests.conftest import ROOT
    r = run_episode(load_config(ROOT / "configs" / "model.yaml",
                                ["speed=0.23", "duration=9", "initial.startup=2", "analysis.warmup=3",
                                 "analysis.steady_strides=3"]))
    row, tl = summarize(r.traces, r.attrs()), gait_timeline(r.traces, r.attrs())
    mine = [s for s in tl if s["time"] >= 3.0 and s["gait"] == row["gait"]]
    assert len(mine) >= 5 and {s["tilt_pair1"] for s in tl} <= {"up", "level", "down", "none"}
    for pair in ("tilt_pair1", "tilt_pair2"):
        assert Counter(s[pair] for s in mine).most_common(1)[0][0] == row[pair]
    assert all((s["pitch_pair1"] < 0) == (s["tilt_pair1"] == "up") for s in mine if s["tilt_pair1"] != "level")


def test_stance_fills_impact_bounces_but_keeps_swings_and_the_record_ends():
    """A 20 ms bounce after landing is stance; a 150 ms swing and an air at either end stay air."""
    from gaitsim.analysis.footfalls import stance
    dt = 0.002
    t = np.arange(0, 1.0, dt)
    c = np.ones((len(t), 2), bool)
    c[(t >= 0.30) & (t < 0.45), 0] = False      # swing, 150 ms
    c[(t >= 0.50) & (t < 0.52), 0] = False      # bounce on landing, 20 ms
    c[t < 0.03, 1] = False                      # air at the start of the record, 30 ms
    c[t >= 0.98, 1] = False                     # and at its end
    s = stance(c, t)
    assert s[(t >= 0.50) & (t < 0.52), 0].all()
    assert not s[(t >= 0.30) & (t < 0.45), 0].any()
    assert not s[t < 0.03, 1].any() and not s[t >= 0.98, 1].any()
    assert (s[:, 0] != c[:, 0]).sum() == 10 and (s[:, 1] == c[:, 1]).all()


def test_flight_fraction_does_not_count_bounces_as_air():
    """A running trot (stance 0.45 of a 0.4 s stride, flight 0.1) whose feet bounce for 10 ms after
    landing: duty and flight come from the debounced contact, the raw flight counts the bounces."""
    from gaitsim.analysis.summary import summarize
    from gaitsim.config import AnalysisConfig
    dt, period = 0.002, 0.4
    t = np.arange(0, 12.0, dt)
    offset = np.array([0.0, 0.5, 0.5, 0.0])                 # LF, RF, LH, RH: diagonal pairs in phase
    phase = (t[:, None] / period + offset[None, :]) % 1.0
    swing = phase < 0.55
    contact = ~swing & ~((phase >= 0.56) & (phase < 0.585))  # air for 10 ms just after each landing
    n = len(t)
    traces = {"time": t, "legs/swing": swing, "legs/contact": contact, "cpg/flexor": swing.astype(float),
              "body/x": 2.0 * t, "body/pitch": np.zeros(n), "body/speed_target": np.full(n, 2.0),
              "legs/load": np.where(contact, 17.0, 0.0)}
    row = summarize(traces, {"seed": 0}, AnalysisConfig())
    assert row["gait"] == "trot"
    assert row["duty_factor"] == pytest.approx(0.45, abs=0.01)
    assert row["flight_fraction"] == pytest.approx(0.10, abs=0.01)
    assert row["flight_fraction_raw"] == pytest.approx(0.15, abs=0.01)
