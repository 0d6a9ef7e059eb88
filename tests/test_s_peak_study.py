"""studies/s_peak_set.py and studies/basic_tilt.py: path 4's map as an override, and the k2 = 0 tilt beside the lag."""
import sys

import pandas as pd

from gaitsim.config import load_config
from tests.conftest import ROOT

sys.path.insert(0, str(ROOT / "studies"))
import basic_tilt  # noqa: E402
import s_peak_set  # noqa: E402


def test_the_override_gives_the_model_file_s_speed_map():
    """The main job's model with the printed --set is path 4's model file, point for point (nine points)."""
    via_set = load_config(ROOT / "configs" / "model.yaml", [s_peak_set.speed_map_override()])
    via_file = load_config(ROOT / "studies" / "s_peak_model.yaml")
    assert via_set.speed_map == via_file.speed_map and len(via_file.speed_map) == 9
    shipped = load_config(ROOT / "configs" / "model.yaml").speed_map
    assert [p for p in via_file.speed_map if p.speed != 1.70] == shipped  # only the 1.70 m/s point is new


def _row(episode, k2, gait="trot", lag=0.0, pitch=0.0, speed=1.0, status="ok", pitch2=None, tilts=("level", "level")):
    return dict(episode=episode, status=status, speed=speed, **{"feedback.k2": k2}, seed=0, gait=gait,
                lag1=lag, lag2=lag, pitch_pair1=pitch, pitch_pair2=pitch if pitch2 is None else pitch2,
                tilt_pair1=tilts[0], tilt_pair2=tilts[1], measured_speed=speed)


def test_each_fed_episode_is_paired_with_its_own_control(tmp_path):
    rows = [_row("a=1,speed=1.0,feedback.k2=0.0,seed=0", 0.0, pitch=0.008),               # nose-down control
            _row("a=1,speed=1.0,feedback.k2=0.07,seed=0", 0.07, "DS-walk", -0.06, 0.009),
            _row("a=2,speed=1.0,feedback.k2=0.0,seed=0", 0.0, pitch=-0.004),              # nose-up control
            _row("a=2,speed=1.0,feedback.k2=0.07,seed=0", 0.07, "trot", 0.03, -0.005),
            _row("a=3,speed=1.0,feedback.k2=0.07,seed=0", 0.07, "trot", 0.01),             # no control: left out
            _row("a=2,speed=1.0,feedback.k2=0.07,seed=1", 0.07, "trot", 0.02, status="fallen")]
    pd.DataFrame(rows).to_csv(tmp_path / "manifest.csv", index=False)
    d = basic_tilt.paired(tmp_path).set_index("variant")
    assert sorted(d.index) == ["a=1", "a=2"]
    assert d.loc["a=1", "pitch0"] == 0.008 and d.loc["a=1", "lag"] == -0.06
    assert d.loc["a=2", "pitch0"] == -0.004 and d.loc["a=2", "gait"] == "trot"


def test_the_figure_is_written_in_both_formats(tmp_path):
    rows = [dict(speed0=v, pitch0=p, lag=-3 * p, gait=g) for v in (0.8, 1.5)
            for p, g in ((-0.004, "trot"), (0.0, "trot"), (0.009, "DS-walk"), (-0.008, "LS-walk"))]
    out = basic_tilt.figure(pd.DataFrame(rows), tmp_path / "tilt")
    assert sorted(p.name for p in out) == ["tilt.png", "tilt.svg"] and all(p.stat().st_size > 1000 for p in out)


def test_pushed_episodes_pair_only_when_asked_and_only_with_the_same_push(tmp_path):
    rows = [{**_row(f"speed=1.0,perturbation.push={p},feedback.k2={k},seed=0", k, lag=lag, pitch=pitch),
             "perturbation.push": p}
            for p, pitch, lag in ((-2.0, -0.004, 0.03), (2.0, 0.008, -0.06)) for k in (0.0, 0.07)]
    pd.DataFrame(rows).to_csv(tmp_path / "manifest.csv", index=False)
    assert basic_tilt.paired(tmp_path).empty                        # lean probes are left out by default
    d = basic_tilt.paired(tmp_path, with_pushes=True).set_index("push")
    assert d.loc[-2.0, "pitch0"] == -0.004 and d.loc[2.0, "pitch0"] == 0.008 and d.loc[2.0, "lag"] == -0.06


def test_a_canter_s_in_phase_pair_and_cell_follow_the_table(tmp_path):
    """--canters: the L-canter's level pair is the 1st, the R-canter's the 2nd (GAIT_TABLE); a canter whose in-phase
    pair reads down sits in the gallop's cell, not its own; the table bins them by the control's pitch."""
    rows = [_row("a=1,speed=1.6,feedback.k2=0.0,seed=0", 0.0, pitch=-0.003, speed=1.6),
            _row("a=1,speed=1.6,feedback.k2=0.07,seed=0", 0.07, "L-canter", pitch=0.001, pitch2=-0.012, speed=1.6,
                 tilts=("level", "up")),
            _row("a=1,speed=1.6,feedback.k2=0.07,seed=1", 0.07, "R-canter", pitch=-0.012, pitch2=0.002, speed=1.6,
                 tilts=("up", "level")),
            _row("a=2,speed=1.6,feedback.k2=0.0,seed=0", 0.0, pitch=0.003, speed=1.6),
            _row("a=2,speed=1.6,feedback.k2=0.07,seed=0", 0.07, "L-canter", pitch=0.009, pitch2=-0.008, speed=1.6,
                 tilts=("down", "up")),
            _row("a=2,speed=1.6,feedback.k2=0.07,seed=1", 0.07, "trot", speed=1.6)]
    pd.DataFrame(rows).to_csv(tmp_path / "manifest.csv", index=False)
    c = basic_tilt.canter_cells(basic_tilt.paired(tmp_path))
    assert len(c) == 3 and list(c.own_cell) == [True, True, False]
    assert list(c.in_phase_pitch) == [0.001, 0.002, 0.009] and list(c.in_phase_tilt) == ["level", "level", "down"]
    t = basic_tilt.canter_table(c, basic_tilt.fast_trots(basic_tilt.paired(tmp_path)))
    assert t.canters.sum() == 3 and t.loc["-5 to -2", "canters"] == 2 and t.loc["+2 to +4", "canters"] == 1
    assert t.loc["-5 to -2", "own_cell"] == 2 and t.loc["+2 to +4", "in_phase_down"] == 1
    assert t.loc["+2 to +4", "fast_trots_level"] == "1 of 1" and t.loc["-5 to -2", "fast_trots_level"] == "0 of 0"
    out = basic_tilt.canter_figure(c, basic_tilt.paired(tmp_path).query("gait == 'trot'"), tmp_path / "canters")
    assert sorted(p.name for p in out) == ["canters.png", "canters.svg"]


def test_a_run_repeated_in_a_second_folder_counts_once_and_the_map_places_every_family(tmp_path):
    """distinct: the same episode under another folder's name (bit-identical lag and pitch) is kept once, a different
    episode at the same setting is not; family_table and map_figure place each family by the control's speed and
    pitch."""
    rows = [_row("speed=1.0,feedback.k2=0.0,seed=0", 0.0, pitch=0.012, speed=1.0),
            _row("speed=1.0,feedback.k2=0.07,seed=0", 0.07, "DS-walk", -0.07, 0.013, speed=1.0),
            _row("speed=1.0,feedback.k2=0.07,seed=1", 0.07, "DS-walk", -0.08, 0.014, speed=1.0),
            _row("speed=2.7,feedback.k2=0.0,seed=0", 0.0, pitch=0.015, speed=2.7),
            _row("speed=2.7,feedback.k2=0.07,seed=0", 0.07, "U-canter-1", -0.06, 0.02, speed=2.7)]
    for name in ("a", "b"):
        (tmp_path / name).mkdir()
        pd.DataFrame(rows).to_csv(tmp_path / name / "manifest.csv", index=False)
    both = pd.concat([basic_tilt.paired(tmp_path / n) for n in ("a", "b")], ignore_index=True)
    d = basic_tilt.distinct(both)
    assert len(both) == 6 and len(d) == 3 and set(d.folder) == {"a"}
    t = basic_tilt.family_table(d)
    assert t.loc["+10 to +50", "0.9-1.3"] == "DS2" and t.loc["+10 to +50", "2.4-3.2"] == "U1"
    out = basic_tilt.map_figure(d, tmp_path / "map", shipped_folder="a")
    assert sorted(p.name for p in out) == ["map.png", "map.svg"]
