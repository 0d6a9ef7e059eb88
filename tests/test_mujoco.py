"""The second physics engine (``physics.engine: mujoco``, gaitsim/body_mujoco.py): the same body, sensed and driven
as in Bullet, and the paper's first claim (no walk without load feedback) measured in it.

The test dependencies install mujoco (pyproject.toml), so CI runs these; without it they are skipped."""
import sys

import numpy as np
import pytest

from gaitsim import run_episode
from gaitsim.analysis import summarize
from gaitsim.body import Body
from gaitsim.config import ConfigError, config_from_dict, load_config
from tests.conftest import ROOT, standing_loads

mujoco = pytest.importorskip("mujoco")
from gaitsim.body_mujoco import MujocoBody  # noqa: E402  (needs mujoco)

URDFS = sorted((ROOT / "urdf").glob("*/*.urdf"))
MODEL = ROOT / "configs" / "model.yaml"


def _cfg(**extra):
    return config_from_dict({"physics": {"engine": "mujoco"}, **extra})


@pytest.mark.filterwarnings("error")
@pytest.mark.parametrize("urdf", URDFS, ids=lambda p: p.parent.name)
def test_every_shipped_urdf_loads_and_steps_in_mujoco(urdf):
    """Each shipped body compiles in MuJoCo, weighs the paper's 7.0 kg and steps 1 s without a warning or a NaN."""
    cfg = load_config(MODEL, ["duration=1", "physics.engine=mujoco", f"model.urdf={urdf}"])
    r = run_episode(cfg)
    assert r.status == "ok", r.reason
    for k, v in r.traces.items():
        if v.dtype.kind == "f":
            assert np.isfinite(v).all(), k


def test_mujoco_reads_the_body_as_bullet_does():
    """Mass, the leg's length at knee slider 0, the foot and the standing height come out the same in both engines."""
    cfg = _cfg()
    with Body(cfg) as b, MujocoBody(cfg) as m:
        assert m.total_mass() == pytest.approx(b.total_mass(), abs=1e-9)
        assert m.min_leg_length == pytest.approx(b.min_leg_length, abs=1e-6)   # Bullet: float32
        assert m.foot_radius == pytest.approx(b.foot_radius, abs=1e-12)
        for pitch in (-0.1, 0.0, 0.1):
            assert m.standing_height(0.19, 0.2, pitch) == pytest.approx(b.standing_height(0.19, 0.2, pitch), abs=1e-12)
        m.reset(0.3, 0.05, 0.4, 0.2, 0.15)
        b.reset(0.3, 0.05, 0.4, 0.2, 0.15)
        sm, sb = m.sense(), b.sense()
        for name in ("x", "z", "pitch", "vx", "pitch_rate", "hip", "length"):
            assert np.allclose(getattr(sm, name), getattr(sb, name), atol=1e-9), name
        assert sm.load == (0.0,) * 4   # 0.3 m up: no foot touches


def test_mujoco_standing_loads_sum_to_weight():
    """Held by the stance PD with the CPG off, the four foot loads carry m*g within 2% (as in Bullet)."""
    cfg = _cfg()
    with MujocoBody(cfg) as body:
        loads = standing_loads(body, cfg)
    weight = 7.0 * cfg.physics.gravity
    assert sum(loads) == pytest.approx(weight, rel=0.02)
    assert all(l > 0.15 * weight for l in loads)


def test_a_push_acts_for_its_step_only_and_moves_the_body_as_in_bullet():
    """In the air, a 7 N push for one step: both engines give the same articulated response, and it stops after
    that step (MuJoCo keeps applied forces until changed; Body.actuate sets them anew)."""
    cfg = _cfg()
    runs = []
    for make in (Body, MujocoBody):
        with make(cfg) as body:
            body.reset(1.0, 0.0, 0.0, 0.0, 0.15)
            vx = []
            for i in range(5):
                body.actuate([0] * 4, [0] * 4, push=7.0 if i == 0 else 0.0)
                body.step()
                vx.append(body.sense().vx)
        runs.append(np.array(vx))
    bullet, muj = runs
    assert np.allclose(muj, bullet, rtol=1e-6)
    # the legs hang free at the hips, so the body responds with less than its 7 kg; then it coasts
    assert 7.0 / 7.0 * cfg.physics.timestep < muj[0] < 7.0 / 4.0 * cfg.physics.timestep
    assert np.allclose(muj[1:], muj[0], rtol=1e-6)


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


def test_slow_walk_needs_load_feedback_in_mujoco_too():
    """The paper's mechanism in the second engine: at 0.23 m/s, seed 0, k2 = 0.07 walks and k2 = 0 trots."""
    def gait(*o):
        r = run_episode(load_config(MODEL, ["duration=16", "analysis.warmup=5", "speed=0.23", "seed=0",
                                            "physics.engine=mujoco", *o]))
        assert r.status == "ok", r.reason
        return summarize(r.traces, r.attrs())
    with_fb, without = gait("feedback.k2=0.07"), gait("feedback.k2=0")
    assert without["gait"] == "trot" and without["steady"]
    assert with_fb["gait"] in ("LS-walk", "DS-walk") and with_fb["steady"]
    assert abs(with_fb["lag1"]) > 0.05 and abs(without["lag1"]) < 0.05


@pytest.mark.slow
@pytest.mark.parametrize("speed, family", [(1.08, "trot"), (1.55, "canter"), (1.85, "gallop"), (2.7, "unusual canter")])
def test_the_gait_sequence_emerges_in_mujoco(speed, family):
    """Seeds 0 and 1 at the main job's speeds give the Bullet main job's gait family; k2 = 0 trots there."""
    from gaitsim.analysis.gaits import FAMILY
    for seed in (0, 1):
        for k2, want in ((0.07, family), (0.0, "trot")):
            r = run_episode(load_config(MODEL, ["duration=20", "analysis.warmup=5", f"speed={speed}", f"seed={seed}",
                                                f"feedback.k2={k2}", "physics.engine=mujoco"]))
            row = summarize(r.traces, r.attrs())
            assert r.status == "ok" and row["steady"], (speed, seed, k2, row["gait"])
            assert FAMILY.get(row["gait"], row["gait"]) == want, (speed, seed, k2, row["gait"])


def test_mujoco_missing_is_a_clear_error(monkeypatch):
    monkeypatch.setitem(sys.modules, "mujoco", None)   # import mujoco now raises ImportError
    with pytest.raises(ConfigError, match=r"physics.engine: mujoco needs the mujoco package.*pip install"):
        MujocoBody(_cfg())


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


def test_a_urdf_with_a_revolute_knee_is_refused_as_in_bullet(tmp_path):
    """A knee of the wrong type would run another mechanism; MuJoCo's body refuses it with Body's words."""
    import xml.etree.ElementTree as ET
    from gaitsim.model import bundled_urdf
    tree = ET.parse(bundled_urdf())
    next(j for j in tree.getroot().iter("joint") if j.get("name") == "LH_knee").set("type", "revolute")
    bad = tmp_path / "q.urdf"
    bad.write_text(ET.tostring(tree.getroot(), encoding="unicode"))
    with pytest.raises(ConfigError, match=r"q.urdf: wrong joint types \(LH_knee is revolute\)"):
        MujocoBody(_cfg(model={"urdf": str(bad)}))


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
