"""The first lift-off of a pair and the touchdown before it (gaitsim.analysis.handover)."""
import numpy as np
import pandas as pd
import pytest

from gaitsim.analysis.gaits import LF, LH, RF, RH, Stride
from gaitsim.analysis.handover import pair_handovers, relation
from gaitsim.report import handover_table


def test_relation_names_side_girdle_and_diagonal():
    assert relation(RH, RF) == relation(LF, LH) == "ipsilateral"
    assert relation(LF, RF) == relation(RH, LH) == "contralateral"
    assert relation(RF, LH) == relation(LF, RH) == "diagonal"
    with pytest.raises(ValueError):
        relation(LF, LF)


def _contact(time, stances):
    """(T, 4) contact from per-leg lists of (touchdown, lift-off) times."""
    c = np.zeros((len(time), 4), dtype=bool)
    for leg, spans in stances.items():
        for a, b in spans:
            c[(time >= a) & (time < b), leg] = True
    return c


def test_the_foot_that_landed_last_before_the_earlier_onset_is_named():
    time = np.arange(0.0, 2.0, 0.001)
    # a walk-like stride: RF lands at 0.90, RH lifts at 1.00 before its pair partner LF (1.05);
    # in pair 1, LH lifts at 1.30 before RF (1.40), the last touchdown before it being LF's at 1.20
    stances = {LF: [(0.0, 1.05), (1.20, 2.0)], RF: [(0.0, 0.60), (0.90, 1.40)],
               LH: [(0.0, 1.30)], RH: [(0.0, 1.00)]}
    traces = {"time": time, "legs/contact": _contact(time, stances)}
    s = Stride(start=1.05, period=0.6, onsets=(1.05, 1.40, 1.30, 1.00), lag1=-0.17, lag2=-0.08, gait="DS-walk")
    (h,) = pair_handovers(traces, [s])
    first, rel, delay = h["pair2"]
    assert (first, rel) == ("hind", "ipsilateral") and delay == pytest.approx(0.10, abs=2e-3)
    first, rel, delay = h["pair1"]
    assert (first, rel) == ("hind", "ipsilateral") and delay == pytest.approx(0.10, abs=2e-3)


def test_no_touchdown_within_a_stride_gives_none():
    time = np.arange(0.0, 2.0, 0.001)
    traces = {"time": time, "legs/contact": np.ones((len(time), 4), dtype=bool)}  # nobody ever lands
    s = Stride(start=1.0, period=0.5, onsets=(1.0, 1.25, 1.25, 1.0), lag1=0.0, lag2=0.0, gait="trot")
    assert pair_handovers(traces, [s])[0]["pair1"][:2] == ("none", "none")


def test_handover_table_counts_split_pair_strides_only():
    row = dict(episode_steady=True, gait="DS-walk", episode_gait="DS-walk", period=0.6, level_threshold=0.05)
    split = dict(row, lag1=-0.10, lag2=-0.10, first_pair1="hind", handover_pair1="ipsilateral",
                 handover_delay_pair1=0.12, first_pair2="hind", handover_pair2="ipsilateral", handover_delay_pair2=0.06)
    level = dict(split, lag1=0.01, lag2=0.01, handover_pair1="diagonal", handover_pair2="diagonal")
    md = handover_table(pd.DataFrame([split, level]))
    line = next(x for x in md.splitlines() if x.startswith("| DS-walk"))
    assert line == "| DS-walk | 2 | 0% | 100% / 0% / 0% | 0.090 | 0.15 |"
