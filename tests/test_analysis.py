"""The classifier on synthetic footfalls of all nine gaits (no simulation)."""
import numpy as np
import pandas as pd
import pytest

from gaitsim.analysis import GAIT_TABLE, strides
from gaitsim.analysis.events import rising_edges
from gaitsim.analysis.gaits import episode_gait, follows
from gaitsim.analysis.table import (cells_with_their_gait, lag_tilt_gradient, lag_tilt_gradient_markdown, rule_share,
                                    rule_share_by_gait, tilt_table_markdown, wilson_interval)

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
    assert rule_share_by_gait(df) == {"trot": (0, 1), "LS-walk": (1, 1), "RT-gallop": (1, 1)}  # the unsteady trot left out
    md = tilt_table_markdown(df)
    assert "2/3 (67%; 95% Wilson interval 21-94%)" in md
    assert "LS-walk x1, trot x1 (rule: LS-walk)" in md
    assert "RT-gallop x1 (rule: RT-gallop)" in md
    assert len(GAIT_TABLE) == 9 and len(set(GAIT_TABLE.values())) == 9


def test_lag_tilt_gradient_reads_each_pair_by_the_role_its_gait_name_gives_it():
    """R-canter: pair 1 splits fore first, pair 2 stays in phase. Four canters whose in-phase pair lags -2 strides
    per rad of nose-down tilt (the rule's way; zero lag at zero tilt counts as agreeing), the fourth's split pair
    fore first while nose-down (against the rule); an unsteady trot is left out."""
    import pandas as pd
    base = {"steady": True, "k2": 0.07, "ramp": False, "status": "ok", "tilt_pair1": "up", "tilt_pair2": "level"}
    rows = [{**base, "gait": "R-canter", "pitch_pair1": -0.03, "lag1": 0.12, "pitch_pair2": t, "lag2": -2.0 * t}
            for t in (0.0, 0.005, 0.01)]
    rows.append({**base, "gait": "R-canter", "pitch_pair1": 0.01, "lag1": 0.10, "pitch_pair2": 0.02, "lag2": -0.04})
    rows.append({**base, "gait": "trot", "steady": False, "pitch_pair1": 0.1, "lag1": 0.3, "pitch_pair2": 0.1,
                 "lag2": 0.3})
    g = lag_tilt_gradient(pd.DataFrame(rows)).set_index(["gait", "pair"])
    inph = g.loc[("R-canter", "in phase")]
    assert inph.pairs == 4 and inph.slope == pytest.approx(-2.0) and inph.r == pytest.approx(-1.0)
    assert inph.rule_sign == 4
    fore = g.loc[("R-canter", "fore first")]
    assert fore.pairs == 4 and fore.rule_sign == 3 and fore.tilt_max == pytest.approx(0.01)
    assert ("trot", "in phase") not in g.index
    assert np.isnan(g.loc[("all", "in phase")].slope) and g.loc[("all", "in phase")].pairs == 4
    assert "| R-canter | in phase | 4 | -0.0349 | -1.00 | 4/4 | +0.00 to +1.15 |" in lag_tilt_gradient_markdown(
        pd.DataFrame(rows))
    assert "fore - hind stance" not in lag_tilt_gradient_markdown(pd.DataFrame(rows))   # no stance columns


def test_stance_gradient_counts_the_fore_stance_longer_when_nose_down_and_has_a_k2_0_control():
    """The stance reading's rule is the pitch's sign (nose-down: fore stance longer), the lag's the opposite; the
    k2 = 0 trots are read apart, as the control line, and never enter the k2 > 0 table."""
    base = {"steady": True, "ramp": False, "status": "ok", "tilt_pair1": "up", "tilt_pair2": "level"}
    rows = [{**base, "k2": 0.07, "gait": "R-canter", "pitch_pair1": -0.03, "lag1": 0.12, "stance_diff_pair1": -0.01,
             "pitch_pair2": p, "lag2": 0.02, "stance_diff_pair2": 0.1 * p} for p in (0.005, 0.01, 0.015)]
    rows += [{**base, "k2": 0.0, "gait": "trot", "pitch_pair1": p, "lag1": 0.0, "stance_diff_pair1": -0.05 * p,
              "pitch_pair2": p, "lag2": 0.0, "stance_diff_pair2": -0.05 * p} for p in (-0.01, 0.01, 0.02)]
    df = pd.DataFrame(rows)
    lag = lag_tilt_gradient(df).set_index(["gait", "pair"])
    stance = lag_tilt_gradient(df, "stance").set_index(["gait", "pair"])
    assert lag.loc[("R-canter", "in phase")].rule_sign == 0       # lags fore first while nose-down
    assert stance.loc[("R-canter", "in phase")].rule_sign == 3    # ... while its fore stance is the longer
    assert stance.loc[("R-canter", "in phase")].slope == pytest.approx(0.1)
    assert stance.loc[("R-canter", "fore first")].rule_sign == 3
    assert ("trot", "in phase") not in stance.index
    control = lag_tilt_gradient(df, "stance", feedback=False).set_index(["gait", "pair"])
    assert control.loc[("trot", "in phase")].pairs == 6 and control.loc[("trot", "in phase")].rule_sign == 0
    md = lag_tilt_gradient_markdown(df)
    assert "| R-canter | in phase | 3 | +0.00175 | +1.00 | 3/3 | +0.29 to +0.86 |" in md
    assert "Control without load feedback (k2 = 0, steady trots)" in md and "the rule's way 0/6 pairs" in md


def test_tilt_table_leaves_out_k2_0_ramps_and_failed_episodes():
    """The rule is about constant-speed episodes with load feedback: a k2 = 0 trot, a ramp or a
    fallen episode in the same folder must not enter the table or its share."""
    import pandas as pd
    rows = [{"gait": "LS-walk", "steady": True, "tilt_pair1": "up", "tilt_pair2": "up", "k2": 0.07,
             "ramp": False, "status": "ok"}]
    for change in ({"k2": 0.0}, {"ramp": True}, {"status": "fell"}):
        rows.append({**rows[0], "gait": "trot", **change})
    df = pd.DataFrame(rows)
    assert rule_share(df) == (1, 1)
    md = tilt_table_markdown(df)
    assert "LS-walk x1 (rule: LS-walk)" in md and "trot" not in md.split("(rule: LS-walk)")[0].split("|")[-1]
    assert "k2 > 0" in md and "push" not in md
    assert cells_with_their_gait(df) == {("up", "up")}
    leaned = pd.concat([df.assign(push=0.0), df.iloc[:1].assign(push=-1.0)], ignore_index=True)
    assert rule_share(leaned) == (2, 2) and "1 of them ran with a push" in tilt_table_markdown(leaned)


def _traces_with_pitch(phases, pitch_of_time, duty=0.6, period=0.6, seconds=12.0, dt=0.002):
    t, sw = synthetic_swing(phases, period=period, duty=duty, seconds=seconds, dt=dt)
    return {"time": t, "legs/swing": sw, "body/pitch": pitch_of_time(t),
            "legs/load": np.full((len(t), 4), 17.0)}


@pytest.mark.parametrize("gait,lag", [("DS-walk", -0.25), ("LS-walk", 0.25)])
def test_one_tilt_window_per_pair_and_stride_even_when_swings_do_not_overlap(gait, lag):
    """Walk lags of 0.25 with a 0.2-stride swing: the two legs of a pair never swing together.
    The pair's window must be the common stance before the pair's paired lift-offs (one per stride)."""
    from gaitsim.analysis.tilt import pair_window, stride_tilts
    from gaitsim.analysis.events import falling_edges
    phases = IDEAL[gait][:2] + (0.5 + lag, lag)
    tr = _traces_with_pitch(phases, lambda t: np.zeros_like(t), duty=0.8)
    st = strides(rising_edges(tr["legs/swing"], tr["time"]), 0.05, t_from=1.0)
    assert {s.gait for s in st} == {gait}
    ends = falling_edges(tr["legs/swing"], tr["time"])
    for s in st:
        for fore, hind in ((1, 2), (0, 3)):
            w = pair_window(ends[fore], ends[hind], s.onsets[fore], s.onsets[hind])
            assert w is not None
            # both legs in stance over the whole window
            sel = (tr["time"] >= w[0] + 0.003) & (tr["time"] < w[1] - 0.003)
            assert not tr["legs/swing"][sel][:, [fore, hind]].any()
            # the window ends at the pair's first lift-off and is the long common stance (> 0.3 stride)
            assert w[1] == pytest.approx(min(s.onsets[fore], s.onsets[hind]))
            assert w[1] - w[0] > 0.3 * s.period
    assert len(stride_tilts(tr, st, 1.0, 0.005)) == len(st)


def test_tilt_sign_follows_pitch():
    from gaitsim.analysis.tilt import stride_tilts
    for value, state in ((0.02, "down"), (-0.02, "up"), (0.001, "level")):
        tr = _traces_with_pitch(IDEAL["trot"], lambda t, v=value: np.full_like(t, v))
        st = strides(rising_edges(tr["legs/swing"], tr["time"]), 0.05, t_from=1.0)
        assert {r[0] for r in stride_tilts(tr, st, 1.0, 0.005)} == {state}


@pytest.mark.parametrize("k,rhythm", [(1, "1:1"), (2, "1:2")])
def test_leg_body_rhythm_from_pitch_harmonics(k, rhythm):
    from gaitsim.analysis.summary import leg_body_rhythm, pitch_harmonics
    period = 0.6
    tr = _traces_with_pitch(IDEAL["trot"], lambda t: 0.03 * np.sin(2 * np.pi * k * t / period + 0.4), period=period)
    st = strides(rising_edges(tr["legs/swing"], tr["time"]), 0.05, t_from=1.0)
    a1, a2 = pitch_harmonics(tr["time"], tr["body/pitch"], st)
    assert (a1 if k == 1 else a2) == pytest.approx(0.03, rel=0.05)
    assert leg_body_rhythm(a1, a2) == rhythm


def test_swing_onsets_are_refined_below_the_record_step():
    """A flexor output rising linearly from 0 at t_on gives t_on back, not the next 2 ms sample."""
    from gaitsim.analysis.events import swing_onsets
    t = np.arange(0, 1.0, 0.002)
    t_on = np.array([0.1013, 0.2507, 0.4019, 0.6001])           # between samples
    yf = np.stack([np.clip(30.0 * (t - x), 0, None) * (t < x + 0.1) for x in t_on], axis=1)
    tr = {"time": t, "legs/swing": yf > 0, "cpg/flexor": yf}
    got = np.array([o[0] for o in swing_onsets(tr)])
    assert np.allclose(got, t_on, atol=1e-9)
    coarse = np.array([o[0] for o in swing_onsets({"time": t, "legs/swing": yf > 0})])  # no flexor trace
    assert np.all(coarse > t_on) and np.all(coarse - t_on < 0.002 + 1e-12)


def test_swing_ends_are_refined_below_the_record_step():
    """A flexor output falling linearly to 0 at t_end gives t_end back, not the next 2 ms sample."""
    from gaitsim.analysis.events import swing_ends
    t = np.arange(0, 1.0, 0.002)
    t_end = np.array([0.1513, 0.3007, 0.4519, 0.7001])          # between samples
    yf = np.stack([np.clip(30.0 * (x - t), 0, None) * (t > x - 0.1) for x in t_end], axis=1)
    tr = {"time": t, "legs/swing": yf > 0, "cpg/flexor": yf}
    got = np.array([e[0] for e in swing_ends(tr)])
    assert np.allclose(got, t_end, atol=1e-9)
    coarse = np.array([e[0] for e in swing_ends({"time": t, "legs/swing": yf > 0})])  # no flexor trace
    assert np.all(coarse > t_end) and np.all(coarse - t_end < 0.002 + 1e-12)


def test_stance_difference_is_the_fore_minus_hind_stance_and_the_lag_is_the_touchdown_offset_minus_it():
    """An R-canter whose split pair's fore leg (RF) lands 0.10 stride before its hind leg (LH) and stays 0.03
    stride longer: it lifts 0.07 stride first, lag +0.07 = touchdown offset 0.10 - stance difference 0.03; the
    in-phase pair's legs swing alike (difference 0)."""
    from gaitsim.analysis.tilt import stance_differences
    period, dt = 0.5, 0.0005
    t = np.arange(0, 10.0, dt)
    swing = np.zeros((len(t), 4), bool)
    # (onset phase, swing length) per leg, LF RF LH RH; RF's swing 0.03 stride shorter than LH's, with
    # RF's onset 0.07 before LH's: RF lands 0.10 before LH
    legs = [(0.0, 0.3), (0.5, 0.27), (0.57, 0.30), (0.0, 0.3)]
    for j, (ph, sw) in enumerate(legs):
        for k in range(-1, int(10 / period) + 1):
            t0 = (k + ph) * period
            swing[(t >= t0) & (t < t0 + sw * period), j] = True
    tr = {"time": t, "legs/swing": swing}
    st = strides(rising_edges(swing, t), 0.05, t_from=1.0)
    assert {s.gait for s in st} == {"R-canter"}
    d = np.array(stance_differences(tr, st))
    assert np.allclose(d[:, 0], 0.03, atol=2 * dt / period)   # pair 1 (RF, LH): RF's stance 0.03 longer
    assert np.allclose(d[:, 1], 0.0, atol=2 * dt / period)
    lag1 = np.array([s.lag1 for s in st])
    assert np.allclose(lag1, 0.07, atol=2 * dt / period)
    touchdown = 0.10
    assert np.allclose(lag1, touchdown - d[:, 0], atol=2 * dt / period)


def test_level_threshold_sensitivity_renames_from_the_lags():
    """A canter whose in-phase pair lags 0.045: R-canter at the 0.05 threshold, RT-gallop at 0.04."""
    import pandas as pd
    from gaitsim.analysis.robustness import level_threshold_sensitivity, relabel_episodes
    st = pd.DataFrame({"file": ["a"] * 12 + ["b"] * 12, "lag1": [0.15] * 12 + [0.0] * 12,
                       "lag2": [-0.045] * 12 + [0.01] * 12})
    assert relabel_episodes(st, 0.05, 10).set_index("file").gait.to_dict() == {"a": "R-canter", "b": "trot"}
    assert relabel_episodes(st, 0.04, 10).set_index("file").gait.to_dict() == {"a": "RT-gallop", "b": "trot"}
    md = level_threshold_sensitivity(st, 10, thresholds=(0.04, 0.05))
    assert "| R-canter | 0 | 1 |" in md and "| RT-gallop | 1 | 0 |" in md and "| trot | 1 | 1 |" in md
    assert relabel_episodes(st, 0.05, 13).steady.sum() == 0     # 12 strides are not 13 in a row
    assert "3x3 cell" not in md                                   # strides without tilts: no rule row


def test_level_threshold_sensitivity_scores_the_renamed_episodes_against_the_3x3_table():
    """The R-canter of the test above (1st pair fore first, 2nd in phase within 0.05), tilted up over its 1st pair
    and level over its 2nd: in its own cell at 0.05; at 0.04 its 2nd pair's -0.045 makes it an RT-gallop, whose cell
    is (up, down). The episode's tilts are read over the renamed gait's strides only, as summarize reads them."""
    import pandas as pd
    from gaitsim.analysis.robustness import level_threshold_sensitivity, relabel_episodes
    n = 12
    st = pd.DataFrame({"file": ["a"] * n + ["b"] * n, "lag1": [0.15] * n + [0.0] * n,
                       "lag2": [-0.045] * n + [0.01] * n,
                       "tilt_pair1": ["up"] * n + ["level"] * n, "tilt_pair2": ["level"] * n + ["level"] * n})
    e = relabel_episodes(st, 0.05, 10).set_index("file")
    assert e.loc["a", "gait"] == "R-canter" and (e.loc["a", "tilt_pair1"], e.loc["a", "tilt_pair2"]) == ("up", "level")
    md = level_threshold_sensitivity(st, 10, thresholds=(0.04, 0.05))
    assert "| in their 3x3 cell | 1 of 2 (50%) | 2 of 2 (100%) |" in md      # RT-gallop at 0.04 wants up, down
    # strides of another gait do not vote: 14 trot strides (two runs of 7) read 'down' over the 1st pair, the 12
    # canter strides between them, the longest run, 'up'
    lag1 = [0.0] * 7 + [0.15] * 12 + [0.0] * 7
    mixed = pd.DataFrame({"file": ["c"] * 26, "lag1": lag1, "lag2": [0.0] * 26,
                          "tilt_pair1": ["up" if x else "down" for x in lag1], "tilt_pair2": ["level"] * 26})
    e = relabel_episodes(mixed, 0.05, 10)
    assert e.gait.iloc[0] == "R-canter" and e.tilt_pair1.iloc[0] == "up"
    # the last row counts the pair-strides whose |lag| sits within 0.005 of each threshold (both pairs, any sign)
    near = pd.DataFrame({"file": ["d"] * 3, "lag1": [0.048, -0.052, 0.041], "lag2": [0.0, 0.0, -0.03]})
    md = level_threshold_sensitivity(near, 10, thresholds=(0.03, 0.04, 0.05))
    assert md.strip().splitlines()[-1] == r"| pair-strides with \|lag\| within 0.005 of it | 1 | 1 | 2 |"


def test_follows_needs_every_family_in_order():
    """A ramp's gaits against the paper's Fig. 4 sequence: every family, in order, others between allowed."""
    assert follows(["LS-walk", "trot", "R-canter", "U-canter-2", "RT-gallop"], ("walk", "trot", "canter", "gallop"))
    assert not follows(["DS-walk", "trot", "R-canter", "U-canter-1"], ("walk", "trot", "canter", "gallop"))  # no gallop
    assert not follows(["DS-walk", "trot", "RT-gallop", "L-canter"], ("walk", "trot", "canter", "gallop"))  # canter after
    assert follows(["U-canter-1", "LT-gallop", "L-canter", "trot", "LS-walk"], ("gallop", "canter", "trot", "walk"))


def test_wilson_interval_matches_the_textbook_values():
    """8 of 10: 0.490-0.943 and 0 of 10: 0-0.278, as any Wilson calculator gives; 0 of 10 keeps a non-zero upper end."""
    lo, hi = wilson_interval(8, 10)
    assert abs(lo - 0.4902) < 5e-4 and abs(hi - 0.9433) < 5e-4
    lo, hi = wilson_interval(0, 10)
    assert lo == 0.0 and abs(hi - 0.2775) < 5e-4
    lo, hi = wilson_interval(77, 106)
    assert lo < 77 / 106 < hi and hi - lo < 0.2


def test_stored_analysis_settings_are_used_and_an_invalid_set_warns():
    from gaitsim.analysis.summary import _analysis_config
    assert _analysis_config({"config": "analysis: {warmup: 8}"}).warmup == 8
    with pytest.warns(UserWarning, match="bogus|classified with the defaults"):
        a = _analysis_config({"name": "x", "config": "analysis: {warmup: 8, bogus: 1}"})
    assert a.warmup != 8


def test_a_pair_without_a_lag_has_no_tilt():
    """An onset missed leaves the pair's lag nan; its tilt window must not be built from the far
    onset the stride keeps (it may be the previous stride's)."""
    from gaitsim.analysis.gaits import Stride
    from gaitsim.analysis.tilt import stride_tilts
    time = np.arange(0.0, 3.0, 0.002)
    swing = np.zeros((len(time), 4), dtype=bool)
    # LF, RF, RH swing at 0.1 and 1.5 s; LH at 0.1, 0.5 and 1.5 s, so a stride that kept LH's 0.5 s
    # onset would get a pair-1 window (0.2, 0.5) s from the stride before
    for leg, starts in ((0, (0.1, 1.5)), (1, (0.1, 1.5)), (2, (0.1, 0.5, 1.5)), (3, (0.1, 1.5))):
        for t0 in starts:
            swing[(time >= t0) & (time < t0 + 0.1), leg] = True
    traces = {"time": time, "body/pitch": np.full(len(time), 0.02), "legs/load": np.ones((len(time), 4)),
              "legs/swing": swing}
    ok = Stride(start=1.5, period=1.0, onsets=(1.5, 1.5, 1.5, 1.5), lag1=0.0, lag2=0.0, gait="trot")
    missed = Stride(start=1.5, period=1.0, onsets=(1.5, 1.5, 0.5, 1.5), lag1=np.nan, lag2=0.0, gait="none")
    (a,) = stride_tilts(traces, [ok], 1.0, 0.005)
    assert a[:2] == ("down", "down")
    (b,) = stride_tilts(traces, [missed], 1.0, 0.005)
    assert b[0] == "none" and not np.isfinite(b[2]) and b[1] == "down"


def test_chance_agreement_of_the_rule():
    """Shuffling the gaits among the episodes: a table built to agree scores far above its shuffles,
    one whose gaits ignore the tilts scores about as its shuffles do."""
    from gaitsim.analysis.table import chance_share, chance_text
    cells = [("up", "up", "LS-walk"), ("level", "level", "trot"), ("up", "down", "RT-gallop"),
             ("down", "up", "LT-gallop"), ("level", "down", "U-canter-2")]
    rows = [dict(tilt_pair1=a, tilt_pair2=b, gait=g, steady=True) for a, b, g in cells for _ in range(6)]
    c = chance_share(pd.DataFrame(rows), permutations=2000)
    assert (c["k"], c["n"]) == rule_share(pd.DataFrame(rows)) == (30, 30) and c["reached"] == 0 and c["p"] == pytest.approx(1 / 2001)
    assert 4 < c["mean"] < 8   # 30 episodes, 5 gaits of 6 each: 6 expected by chance
    # the same gaits, cells scrambled: no better than shuffled
    rng = np.random.default_rng(3)
    gaits = [r["gait"] for r in rows]
    scrambled = pd.DataFrame([dict(r, gait=g) for r, g in zip(rows, rng.permutation(gaits))])
    s = chance_share(scrambled, permutations=2000)
    assert s["p"] > 0.05
    assert chance_text(pd.DataFrame(rows)).startswith("By chance")
