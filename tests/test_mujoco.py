"""The second physics engine (``physics.engine: mujoco``, gaitsim/body_mujoco.py): its own settings. What it shares
with the third engine (the body read and driven as in Bullet, the paper's mechanism) is in tests/test_engines.py.

The test dependencies install mujoco (pyproject.toml), so CI runs these; without it they are skipped."""
import numpy as np
import pytest

from gaitsim import run_episode
from gaitsim.config import ConfigError, config_from_dict, load_config
from tests.conftest import ROOT

mujoco = pytest.importorskip("mujoco")

MODEL = ROOT / "configs" / "model.yaml"


def _cfg(**extra):
    return config_from_dict({"physics": {"engine": "mujoco"}, **extra})


def test_mujoco_episode_is_reproducible_and_says_its_engine():
    cfg = load_config(MODEL, ["duration=1", "physics.engine=mujoco", "speed=1.08"])
    a, b = run_episode(cfg), run_episode(cfg)
    for k in a.traces:
        assert np.array_equal(a.traces[k], b.traces[k]), k
    other = run_episode(load_config(MODEL, ["duration=1", "physics.engine=mujoco", "speed=1.08", "seed=1"]))
    assert not np.array_equal(a.traces["cpg/flexor"], other.traces["cpg/flexor"])
    assert a.physics["engine"] == "mujoco" and a.physics["fixed_time_step"] == cfg.physics.timestep
    assert a.physics["mujoco_version"] == mujoco.__version__
    assert a.physics["contact_solref"] == [cfg.physics.mujoco_contact_timeconst, 1.0]
    assert len(a.physics["contact_solimp"]) == 5 and len(a.physics["joint_limit_solref"]) == 2


@pytest.mark.parametrize("settings, key, words", [
    ({"contact_stiffness": 1e5, "contact_damping": 300}, "contact_stiffness", "mujoco_contact_timeconst instead"),
    ({"mujoco_contact_timeconst": 0.0005}, "mujoco_contact_timeconst", "under two time steps"),
])
def test_a_contact_setting_mujoco_cannot_honour_is_rejected(tmp_path, settings, key, words):
    bad = tmp_path / "bad.yaml"
    bad.write_text("physics:\n  engine: mujoco\n  timestep: 0.0005\n"
                   + "".join(f"  {k}: {v}\n" for k, v in settings.items()))
    with pytest.raises(ConfigError, match=rf"bad.yaml.*physics.{key}.*{words}"):
        load_config(bad)


def test_a_mujoco_contact_setting_is_refused_under_bullet(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("physics:\n  mujoco_contact_timeconst: 0.004\n")
    with pytest.raises(ConfigError, match=r"bad.yaml.*physics.mujoco_contact_timeconst.*MuJoCo setting; engine is pybullet"):
        load_config(bad)
    assert load_config(bad, ["physics.engine=mujoco"]).physics.mujoco_contact_timeconst == 0.004


def test_the_friction_time_constant_is_mujocos_and_at_least_two_steps(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("physics:\n  mujoco_friction_timeconst: 0.02\n")
    with pytest.raises(ConfigError, match=r"bad.yaml.*physics.mujoco_friction_timeconst.*MuJoCo setting; engine is pybullet"):
        load_config(bad)
    assert load_config(bad, ["physics.engine=mujoco"]).physics.mujoco_friction_timeconst == 0.02
    with pytest.raises(ConfigError, match=r"mujoco_friction_timeconst.*under two time steps"):
        load_config(bad, ["physics.engine=mujoco", "physics.mujoco_friction_timeconst=0.0005"])
