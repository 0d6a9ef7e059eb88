"""studies/lean_map_figure.py: the lean studies' episodes, each marked in or out of its gait's own 3x3 cell."""
import sys

import pandas as pd

from tests.conftest import ROOT

sys.path.insert(0, str(ROOT / "studies"))
import lean_map_figure as lm  # noqa: E402


def _summary(folder, rows):
    folder.mkdir()
    base = {"ramp": False, "k2": 0.07, "status": "ok", "steady": True, "speed_param": 0.35, "seed": 0}
    pd.DataFrame([{**base, **r} for r in rows]).to_csv(folder / "summary.csv", index=False)
    return folder


def test_own_cell_is_the_rule_cell_of_a_steady_gait_and_k2_0_ramps_and_repeats_are_left_out(tmp_path):
    a = _summary(tmp_path / "a", [
        {"push": 4.0, "gait": "DS-walk", "tilt_pair1": "down", "tilt_pair2": "down"},              # own cell
        {"push": 0.0, "gait": "DS-walk", "tilt_pair1": "up", "tilt_pair2": "up", "seed": 1},       # LS cell
        {"push": 1.0, "gait": "DS-walk", "tilt_pair1": "down", "tilt_pair2": "down", "steady": False},
        {"push": 4.0, "gait": "trot", "tilt_pair1": "down", "tilt_pair2": "down", "k2": 0.0, "seed": 2},
        {"push": 4.0, "gait": "trot", "tilt_pair1": "level", "tilt_pair2": "level", "ramp": True, "seed": 3}])
    b = _summary(tmp_path / "b", [{"push": 4.0, "gait": "DS-walk", "tilt_pair1": "up", "tilt_pair2": "up"}])
    d = lm.lean_frame([a, b])
    assert len(d) == 3                      # k2 = 0 and the ramp dropped; b's repeat of (0.35, +4, seed 0) too
    assert list(d.sort_values("push").own_cell) == [False, False, True]
    made = lm.main([str(a), "--out", str(tmp_path / "fig")]) or list(tmp_path.glob("fig.*"))
    assert {p.suffix for p in made} == {".png", ".svg"}
