"""studies/engine_figure.py: one panel per engine, named from the episode files' own physics record."""
import sys

import pandas as pd
import pytest

from gaitsim import run_episode
from gaitsim.config import load_config
from tests.conftest import ROOT

sys.path.insert(0, str(ROOT / "studies"))
import engine_figure  # noqa: E402


@pytest.fixture(scope="module")
def folders(tmp_path_factory):
    """Three folders of one smoke episode each, one per engine, with a summary.csv that also lists a ramp and a
    lean probe (which the figure leaves out)."""
    out = {}
    for engine in ("pybullet", "mujoco", "dart"):
        d = tmp_path_factory.mktemp(engine)
        run_episode(load_config(ROOT / "configs" / "smoke.yaml", [f"physics.engine={engine}"])).save(d / "a.h5")
        rows = [dict(file="a.h5", k2=0.07, ramp=False, push=None, status="ok", gait="trot", steady=True, speed=1.0),
                dict(file="a.h5", k2=0.07, ramp=True, push=None, status="ok", gait="trot", steady=True, speed=1.0),
                dict(file="a.h5", k2=0.07, ramp=False, push=4.0, status="ok", gait="trot", steady=True, speed=1.0),
                dict(file="a.h5", k2=0.0, ramp=False, push=None, status="ok", gait="trot", steady=True, speed=1.0)]
        pd.DataFrame(rows).to_csv(d / "summary.csv", index=False)
        out[engine] = d
    return out


def test_each_folder_is_named_by_its_engine_and_only_unperturbed_feedback_episodes_count(folders):
    b = engine_figure.constant_speed_with_feedback(folders["pybullet"])
    m = engine_figure.constant_speed_with_feedback(folders["mujoco"])
    d = engine_figure.constant_speed_with_feedback(folders["dart"])
    assert len(b) == len(m) == len(d) == 1                # the ramp, the lean probe and k2 = 0 are left out
    assert b.engine.iloc[0].startswith("Bullet (") and m.engine.iloc[0].startswith("MuJoCo (")
    assert d.engine.iloc[0].startswith("DART (")


def test_a_folder_without_feedback_episodes_is_refused(tmp_path):
    pd.DataFrame([dict(file="a.h5", k2=0.0, ramp=False, push=None, status="ok")]).to_csv(tmp_path / "summary.csv")
    with pytest.raises(SystemExit, match="no constant-speed episode with k2 > 0"):
        engine_figure.constant_speed_with_feedback(tmp_path)
