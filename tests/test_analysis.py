"""The classifier on synthetic footfalls of all nine gaits (no simulation)."""
import numpy as np
import pytest

from gaitsim.analysis import GAIT_TABLE, strides
from gaitsim.analysis.events import rising_edges
from gaitsim.analysis.gaits import episode_gait
from gaitsim.analysis.table import rule_share, tilt_table_markdown

# swing-onset phase of (LF, RF, LH, RH) for each gait, lags of 0.2 where a pair splits
Q = 0.2
IDEAL = {
    "trot": (0, 0.5, 0.5, 0),
    "LS-walk": (0, 0.5, 0.5 + Q, Q),          # LF-RH-RF-LH
    "DS-walk": (0, 0.5, 0.5 - Q, -Q),         # LF-LH-RF-RH
    "R-canter": (0, 0.5, 0.5 + Q, 0),         # (LF+RH)-RF-LH
    "L-canter": (0, 0.5, 0.5, Q),             # LF-RH-(RF+LH)
    "U-canter-1": (0, 0.5, 0.5 - Q, 0),
    "U-canter-2": (0, 0.5, 0.5, -Q),
    "RT-gallop": (0, 0.5, 0.5 + Q, -Q),       # LF-RF-LH-RH
    "LT-gallop": (0, 0.5, 0.5 - Q, Q),        # LF-RH-LH-RF
}


def synthetic_swing(phases, period=0.6, duty=0.6, seconds=12.0, dt=0.002, jitter=0.0, seed=0):
    rng = np.random.default_rng(seed)
    t = np.arange(0, seconds, dt)
    swing = np.zeros((len(t), 4), bool)
    for j, ph in enumerate(phases):
        for k in range(-1, int(seconds / period) + 2):
            t0 = (k + ph % 1.0) * period + rng.normal(0, jitter)
            swing[(t >= t0) & (t < t0 + (1 - duty) * period), j] = True
    return t, swing


@pytest.mark.parametrize("gait", list(IDEAL))
def test_nine_ideal_patterns_are_named(gait):
    t, sw = synthetic_swing(IDEAL[gait], jitter=0.004)
    st = strides(rising_edges(sw, t), 0.05, t_from=1.0)
    assert len(st) >= 15
    name, steady, _ = episode_gait(st, 10)
    assert name == gait and steady


def test_swing_orders_match_the_paper():
    """The phases above reproduce the paper's written swing orders."""
    order = lambda g: "-".join(np.array(["LF", "RF", "LH", "RH"])[np.argsort(np.array(IDEAL[g]) % 1.0)])
    assert order("LS-walk") == "LF-RH-RF-LH"
    assert order("DS-walk") == "LF-LH-RF-RH"
    assert order("RT-gallop") == "LF-RF-LH-RH"
    assert order("LT-gallop") == "LF-RH-LH-RF"


def test_irregular_pattern_is_not_steady():
    rng = np.random.default_rng(1)
    t, sw = synthetic_swing(IDEAL["trot"], jitter=0.0)
    # re-randomise the hind legs' phases every stride
    parts = [synthetic_swing((0, 0.5, 0.5 + rng.uniform(-.3, .3), rng.uniform(-.3, .3)), seconds=0.6)[1]
             for _ in range(20)]
    sw = np.concatenate(parts)
    t = np.arange(len(sw)) * 0.002
    _, steady, _ = episode_gait(strides(rising_edges(sw, t), 0.05), 10)
    assert not steady


def test_tilt_table_counts_and_rule_share():
    import pandas as pd
    df = pd.DataFrame([
        {"gait": "LS-walk", "steady": True, "tilt_pair1": "up", "tilt_pair2": "up"},
        {"gait": "trot", "steady": True, "tilt_pair1": "up", "tilt_pair2": "up"},
        {"gait": "RT-gallop", "steady": True, "tilt_pair1": "up", "tilt_pair2": "down"},
        {"gait": "trot", "steady": False, "tilt_pair1": "down", "tilt_pair2": "up"},
    ])
    assert rule_share(df) == (2, 3)
    md = tilt_table_markdown(df)
    assert "LS-walk x1, trot x1 (rule: LS-walk)" in md
    assert "RT-gallop x1 (rule: RT-gallop)" in md
    assert len(GAIT_TABLE) == 9 and len(set(GAIT_TABLE.values())) == 9
