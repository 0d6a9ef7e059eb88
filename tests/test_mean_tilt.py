"""studies/mean_tilt.py: each feedback episode paired with its own variant's trot without feedback."""
import sys

import numpy as np
import pandas as pd

from tests.conftest import ROOT

sys.path.insert(0, str(ROOT / "studies"))
import mean_tilt  # noqa: E402


def _study_csv(tmp_path, rows, name):
    path = tmp_path / name
    pd.DataFrame(rows, columns=["setting", "target", "k2", "seed", "gait", "pitch_mean", "status"]).to_csv(path, index=False)
    return path


def test_pairs_by_variant_and_speed_and_drops_non_trotting_partners(tmp_path):
    base = _study_csv(tmp_path, [
        ("A", 1.08, 0.0, 0, "trot", np.radians(0.1), "ok"), ("A", 1.08, 0.0, 1, "trot", np.radians(0.3), "ok"),
        ("B", 1.08, 0.0, 0, "trot", np.radians(-0.6), "ok"),
        ("C", 1.08, 0.0, 0, "LS-walk", 0.0, "ok"),          # without feedback it does not trot: no partner
        ("A", 2.40, 0.0, 0, "trot", 0.0, "ok")], "k2_0.csv")
    fb = _study_csv(tmp_path, [
        ("A", 1.08, 0.07, 0, "trot", 0.0, "ok"), ("B", 1.08, 0.07, 0, "LS-walk", 0.0, "ok"),
        ("B", 1.08, 0.07, 1, "LS-walk", 0.0, "fell"),       # fallen episodes are left out
        ("C", 1.08, 0.07, 0, "DS-walk", 0.0, "ok"),
        ("A", 2.40, 0.07, 0, "RT-gallop", 0.0, "ok"),       # outside the trotting speeds
        ("A", 1.08, 0.05, 0, "trot", 0.0, "ok")], "k2.csv")  # another feedback gain
    df = pd.concat([mean_tilt.load(f"s={base}:setting"), mean_tilt.load(f"s={fb}:setting")], ignore_index=True)
    out = mean_tilt.paired(df, 0.07)
    by_variant = {setting: (p0, gait) for setting, p0, gait in zip(out.setting, out.p0, out.gait)}
    assert sorted(by_variant) == [("s", "A"), ("s", "B")]
    assert np.isclose(by_variant["s", "A"][0], 0.2)      # its partner's mean pitch over seeds, in deg
    assert np.isclose(by_variant["s", "B"][0], -0.6) and by_variant["s", "B"][1] == "LS-walk"


def test_sweep_summaries_are_read_at_constant_speed_from_the_upright_start(tmp_path):
    path = tmp_path / "summary.csv"
    pd.DataFrame({"speed_target": [1.08, 1.08, 1.08], "k2": [0.0, 0.0, 0.0], "seed": [0, 0, 0],
                  "gait": ["trot"] * 3, "pitch_mean": [0.0, 1.0, 1.0], "status": ["ok"] * 3,
                  "ramp": [False, True, False], "initial_pitch": [0.0, 0.0, 0.08]}).to_csv(path, index=False)
    df = mean_tilt.load(f"paper={path}")
    assert len(df) == 1 and df.pitch_mean.iloc[0] == 0.0 and df.setting.iloc[0] == ("paper",)
