"""studies/sensitivity.py: each manifest row's variant, and the per-variant scores against the shipped model."""
import sys

import numpy as np
import pandas as pd

from tests.conftest import ROOT

sys.path.insert(0, str(ROOT / "studies"))
import sensitivity  # noqa: E402


def _manifest() -> pd.DataFrame:
    """Two speeds x two seeds per variant: shipped, cpg.ta 10% up, k2 10% down (k2 > 0 rows), and k2 = 0 controls."""
    rows = []
    def add(ta, k2, gaits, status="ok", steady=True):
        for (speed, seed), g in zip([(0.23, 0), (0.23, 1), (1.55, 0), (1.55, 1)], gaits):
            tilts = {"LS-walk": ("up", "up"), "DS-walk": ("down", "down"), "trot": ("level", "level"),
                     "R-canter": ("up", "level"), "L-canter": ("level", "level")}[g]   # the L-canter off its cell
            rows.append({"speed": speed, "feedback.k2": k2, "seed": seed, "cpg.ta": ta, "status": status,
                         "gait": g, "steady": steady, "tilt_pair1": tilts[0], "tilt_pair2": tilts[1]})
    add(np.nan, 0.07, ["LS-walk", "DS-walk", "R-canter", "L-canter"])
    add(np.nan, 0.0, ["trot"] * 4)
    add(0.66, 0.07, ["LS-walk", "LS-walk", "trot", "L-canter"])
    add(0.66, 0.0, ["trot", "trot", "trot", "R-canter"])
    add(np.nan, 0.063, ["DS-walk", "DS-walk", "trot", "trot"])
    return pd.DataFrame(rows)


def test_each_row_is_named_by_the_key_its_block_varies():
    names = sensitivity.variants(_manifest())
    assert list(dict.fromkeys(names)) == ["shipped", "cpg.ta=0.66", "feedback.k2=0.063"]
    assert (names == "shipped").sum() == 8      # k2 = 0.07 and the k2 = 0 control


def test_scores_compare_seed_for_seed_with_the_shipped_model():
    t = sensitivity.score(_manifest()).set_index("variant")
    assert t.loc["shipped", "nine"] == "4/9" and t.loc["shipped", "k2 = 0 trots"] == "4/4"
    assert t.loc["shipped", "3x3"] == "3/4 (75%)"             # the L-canter read level-level
    ta = t.loc["cpg.ta=0.66"]
    assert ta["as shipped"] == "2/4"                          # seed 0's LS-walk and seed 1's L-canter
    assert ta["missing"] == "DS RC U1 U2 RG LG" and ta["nine"] == "3/9"
    assert ta["k2 = 0 trots"] == "3/4"                        # a non-trot without feedback is reported
    assert t.loc["feedback.k2=0.063", "k2 = 0 trots"] == "-"  # no control for the gain itself
    assert t.loc["feedback.k2=0.063", "gaits, k2 > 0 (by target speed, then seed)"] == "DS DS | T T"


def test_unsteady_fallen_and_pending_episodes_are_marked():
    m = _manifest()
    m.loc[0, "steady"], m.loc[1, "status"], m.loc[2, "status"] = False, "fell", "pending"
    t = sensitivity.score(m).set_index("variant")
    assert t.loc["shipped", "gaits, k2 > 0 (by target speed, then seed)"] == "~LS X | . LC"
    assert t.loc["shipped", "falls"] == 1


def test_a_folder_without_the_shipped_model_scores_no_seed_for_seed_match():
    m = _manifest()
    t = sensitivity.score(m[sensitivity.variants(m) != "shipped"]).set_index("variant")
    assert (t["as shipped"] == "-").all() and t.loc["cpg.ta=0.66", "nine"] == "3/9"


def test_the_follow_up_adds_the_gaits_it_found_to_the_variant_they_belong_to():
    m = _manifest()
    extra = m[sensitivity.variants(m) == "cpg.ta=0.66"].assign(gait="DS-walk")
    t = sensitivity.with_follow_up(sensitivity.score(m), m, extra).set_index("variant")
    assert t.loc["cpg.ta=0.66", "nine, with follow-up"] == "4/9"
    assert t.loc["cpg.ta=0.66", "still missing"] == "RC U1 U2 RG LG"
    assert t.loc["shipped", "nine, with follow-up"] == "4/9"             # nothing added where the follow-up has none


def _timeline(*runs):
    return [{"gait": g, "speed_target": 1.0} for g, n in runs for _ in range(n)]


def test_ramps_are_scored_per_variant_by_the_gaits_they_hold_five_strides():
    m = pd.DataFrame({"file": ["a.h5", "b.h5", "c.h5", "d.h5"], "feedback.k2": [0.07] * 4,
                      "cpg.ta": [np.nan, np.nan, 0.66, 0.66], "speed": ["{}"] * 4})
    up = _timeline(("LS-walk", 6), ("trot", 9), ("R-canter", 5), ("RT-gallop", 8))
    skip = _timeline(("DS-walk", 6), ("trot", 9), ("R-canter", 4), ("U-canter-2", 8))   # a 4-stride canter is not held
    down = _timeline(("RT-gallop", 6), ("R-canter", 6), ("trot", 9), ("DS-walk", 5))
    ramps = [{"file": f, "seed": 0, "ramp_kind": k, "status": "ok", "timeline": t}
             for f, k, t in [("a.h5", "accel", up), ("b.h5", "decel", down), ("c.h5", "accel", skip),
                             ("d.h5", "decel", down[:-5])]]
    t = sensitivity.ramp_score(m, ramps).set_index("variant")
    assert t.loc["shipped", "accel seed 0"] == "LS > T > RC > RG" and t.loc["shipped", "accel in order"] == 1
    assert t.loc["shipped", "decel in order"] == 1 and t.loc["shipped", "decel ends"] == "DS"
    assert t.loc["cpg.ta=0.66", "accel seed 0"] == "DS > T > U2" and t.loc["cpg.ta=0.66", "accel in order"] == 0
    assert t.loc["cpg.ta=0.66", "decel in order"] == 0 and t.loc["cpg.ta=0.66", "decel ends"] == "none"
    assert t.loc["shipped", "canter strides"] == "a0:5 d0:6"          # every canter stride, held or not
    assert t.loc["cpg.ta=0.66", "canter strides"] == "a0:4 d0:6"
    assert sensitivity.canter_strides(m, ramps) == {"accel": [4], "decel": [6]}   # the shipped left out


def test_a_row_that_varies_several_constants_is_a_numbered_draw_shared_with_its_control():
    m = pd.DataFrame({"speed": [1.0] * 4, "seed": [0] * 4, "feedback.k2": [0.07, 0.0, 0.072, 0.0],
                      "cpg.ta": [np.nan, np.nan, 0.61, 0.61], "cpg.b": [np.nan, np.nan, -0.79, -0.79]})
    m = pd.concat([m, m.iloc[2:].assign(**{"cpg.ta": 0.59})], ignore_index=True)
    assert list(sensitivity.variants(m)) == ["shipped", "shipped", "joint 1", "joint 1", "joint 2", "joint 2"]


def test_a_follow_up_draw_is_matched_by_its_values_not_by_where_it_comes():
    def draw(ta, gait, speed):
        return {"speed": speed, "seed": 0, "feedback.k2": 0.07, "cpg.ta": ta, "cpg.b": -0.8, "status": "ok",
                "gait": gait, "steady": True, "tilt_pair1": "level", "tilt_pair2": "level"}
    m = pd.DataFrame([draw(0.61, "trot", 1.0), draw(0.59, "trot", 1.0)])
    follow_up = pd.DataFrame([draw(0.59, "L-canter", 1.6)])            # draw 2 of m, first here
    t = sensitivity.with_follow_up(sensitivity.score(m), m, follow_up).set_index("variant")
    assert t.loc["joint 2", "nine, with follow-up"] == "2/9" and t.loc["joint 1", "nine, with follow-up"] == "1/9"


def _speed_path_row(key: str, factor: float, **extra) -> dict:
    """A row of studies/sensitivity_speed_path.yaml: ``key`` times ``factor`` at every speed_map point."""
    points = sensitivity.SHIPPED.speed_map
    return {**{f"speed_map.{i}.{key}": getattr(p, key) * factor for i, p in enumerate(points)}, **extra}


def test_a_speed_parameter_scaled_at_every_point_is_named_by_its_factor():
    base = {"speed": 1.0, "seed": 0, "feedback.k2": 0.07}
    rows = [_speed_path_row("stance_hip_kp", 0.9, **base), _speed_path_row("s", 1.1, **base),
            {**_speed_path_row("s", 1.1, **base), "speed_map.0.s": 1.71}]      # one point not scaled: a draw
    names = list(sensitivity.variants(pd.DataFrame(rows)))
    assert names == ["speed_map.stance_hip_kp x0.9", "speed_map.s x1.1", "joint 1"]


def test_the_speed_factor_is_the_controls_speed_over_the_shipped_models_seed_for_seed():
    rows = []
    for speed, v in [(1.0, 1.02), (2.0, 2.1)]:
        common = {"speed": speed, "seed": 0, "feedback.k2": 0.0, "status": "ok"}
        rows.append({**common, "measured_speed": v})
        rows.append(_speed_path_row("stance_hip_target", 1.1, **common, measured_speed=v * (1.1 if speed < 1.5 else 1.2)))
    rows.append(_speed_path_row("stance_hip_target", 1.1, speed=1.0, seed=0, **{"feedback.k2": 0.07},
                                status="ok", measured_speed=5.0))           # k2 > 0 rows do not count
    f = sensitivity.speed_factor(pd.DataFrame(rows))
    assert f["shipped"] == "1.00 (1.00-1.00)" and f["speed_map.stance_hip_target x1.1"] == "1.15 (1.10-1.20)"
