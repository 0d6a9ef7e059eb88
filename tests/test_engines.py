"""The second and third physics engines (``physics.engine: mujoco`` and ``dart``): the same body, sensed and driven as
in Bullet, and the paper's mechanism in each. Each engine's own settings are tested in tests/test_mujoco.py and
tests/test_dart.py. The test dependencies install both (pyproject.toml), so CI runs these; without one its tests are
skipped."""
import importlib
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from gaitsim import LEGS, run_episode
from gaitsim.analysis import summarize
from gaitsim.body import Body
from gaitsim.config import ConfigError, config_from_dict, load_config
from tests.conftest import ROOT, standing_loads

URDFS = sorted((ROOT / "urdf").glob("*/*.urdf"))
MODEL = ROOT / "configs" / "model.yaml"
ENGINES = {"mujoco": ("mujoco", "gaitsim.body_mujoco", "MujocoBody"), "dart": ("dartpy", "gaitsim.body_dart", "DartBody")}


@pytest.fixture(params=sorted(ENGINES))
def engine(request):
    """(engine name, its body class); skipped where the engine's package is not installed."""
    package, module, cls = ENGINES[request.param]
    pytest.importorskip(package)
    return request.param, getattr(importlib.import_module(module), cls)


def _cfg(name, **extra):
    return config_from_dict({"physics": {"engine": name}, **extra})


def _stand(body, cfg, steps, pitch_torque=0.0):
    st = cfg.pd.stance
    body.reset(body.standing_height(st.length_target), 0.0, 0.0, 0.0, st.length_target)
    for _ in range(steps):
        s = body.sense()
        body.actuate([-20 * h - 1.0 * w for h, w in zip(s.hip, s.hip_rate)],
                     [st.length_kp * (st.length_target - l) - st.length_kd * v for l, v in zip(s.length, s.length_rate)],
                     pitch_torque=pitch_torque)
        body.step()
    return np.array(body.sense().load)


@pytest.mark.filterwarnings("error")
@pytest.mark.parametrize("urdf", URDFS, ids=lambda p: p.parent.name)
def test_every_shipped_urdf_loads_and_steps_silently(engine, urdf, capfd):
    """Each shipped body loads, weighs the paper's 7.0 kg and steps 1 s without a NaN, a Python warning or a word on
    the terminal from the engine's C++ side."""
    r = run_episode(load_config(MODEL, ["duration=1", f"physics.engine={engine[0]}", f"model.urdf={urdf}"]))
    assert r.status == "ok", r.reason
    for k, v in r.traces.items():
        if v.dtype.kind == "f":
            assert np.isfinite(v).all(), k
    out, err = capfd.readouterr()
    said = (out + err).lower()
    assert "warning" not in said and "error" not in said, out + err


def test_the_engine_reads_the_body_as_bullet_does(engine):
    """Mass, the leg's length at knee slider 0, the foot, the standing height, the state after a reset and after one
    step of free fall come out as in Bullet."""
    name, make = engine
    cfg = _cfg(name)
    with Body(cfg) as b, make(cfg) as e:
        assert e.total_mass() == pytest.approx(b.total_mass(), abs=1e-9)
        assert e.min_leg_length == pytest.approx(b.min_leg_length, abs=1e-6)   # Bullet: float32
        assert e.foot_radius == pytest.approx(b.foot_radius, abs=1e-12)
        for pitch in (-0.1, 0.0, 0.1):
            assert e.standing_height(0.19, 0.2, pitch) == pytest.approx(b.standing_height(0.19, 0.2, pitch), abs=1e-12)
        for body in (e, b):
            body.reset(0.3, 0.05, 0.4, 0.2, 0.15)
        se, sb = e.sense(), b.sense()
        for q in ("x", "z", "pitch", "vx", "pitch_rate", "hip", "length"):
            assert np.allclose(getattr(se, q), getattr(sb, q), atol=1e-9), q
        for body in (e, b):   # one step in the air: the same free fall, and no foot touches 0.3 m up
            body.actuate([0] * 4, [0] * 4)
            body.step()
        se, sb = e.sense(), b.sense()
        for q in ("z", "vx", "pitch_rate", "hip_rate", "length_rate"):
            assert np.allclose(getattr(se, q), getattr(sb, q), atol=1e-6), q
        assert se.load == (0.0,) * 4


def test_standing_loads_sum_to_weight_each_on_its_own_leg(engine):
    """Held by the stance PD with the CPG off, the four foot loads carry m*g within 2%; under a 5 N m nose-down torque
    the fore feet carry more than the hind ones, leg for leg within 2% of Bullet's (a foot mapped to the wrong leg
    would swap them)."""
    name, make = engine
    cfg = _cfg(name)
    with make(cfg) as body:
        loads = standing_loads(body, cfg)
        pitched = _stand(body, cfg, 3000, pitch_torque=5.0)
    weight = 7.0 * cfg.physics.gravity
    assert sum(loads) == pytest.approx(weight, rel=0.02)
    assert all(l > 0.15 * weight for l in loads)
    with Body(cfg) as b:
        bullet = _stand(b, cfg, 3000, pitch_torque=5.0)
    fore = [i for i, leg in enumerate(LEGS) if leg.endswith("F")]
    hind = [i for i, leg in enumerate(LEGS) if leg.endswith("H")]
    assert pitched[fore].min() > pitched[hind].max() + 5.0, pitched
    assert np.allclose(pitched, bullet, rtol=0.02), (pitched, bullet)


def test_a_push_acts_for_its_step_only_and_moves_the_body_as_in_bullet(engine):
    """In the air, a 7 N push for one step: the engine gives Bullet's articulated response, and it stops after that
    step (MuJoCo keeps applied forces until changed, DART clears them; the bodies set them anew every step)."""
    name, make = engine
    cfg = _cfg(name)
    runs = []
    for mk in (Body, make):
        with mk(cfg) as body:
            body.reset(1.0, 0.0, 0.0, 0.0, 0.15)
            vx = []
            for i in range(5):
                body.actuate([0] * 4, [0] * 4, push=7.0 if i == 0 else 0.0)
                body.step()
                vx.append(body.sense().vx)
        runs.append(np.array(vx))
    bullet, other = runs
    assert np.allclose(other, bullet, rtol=1e-6)
    # the legs hang free at the hips, so the body responds with less than its 7 kg; then it coasts
    assert 7.0 / 7.0 * cfg.physics.timestep < other[0] < 7.0 / 4.0 * cfg.physics.timestep
    assert np.allclose(other[1:], other[0], rtol=1e-6)


def test_slow_walk_needs_load_feedback_in_each_engine(engine):
    """The paper's mechanism: at 0.23 m/s, seed 0, k2 = 0.07 walks and k2 = 0 trots."""
    def gait(*o):
        r = run_episode(load_config(MODEL, ["duration=16", "analysis.warmup=5", "speed=0.23", "seed=0",
                                            f"physics.engine={engine[0]}", *o]))
        assert r.status == "ok", r.reason
        return summarize(r.traces, r.attrs())
    with_fb, without = gait("feedback.k2=0.07"), gait("feedback.k2=0")
    assert without["gait"] == "trot" and without["steady"]
    assert with_fb["gait"] in ("LS-walk", "DS-walk") and with_fb["steady"]
    assert abs(with_fb["lag1"]) > 0.05 and abs(without["lag1"]) < 0.05


@pytest.mark.slow
@pytest.mark.parametrize("speed, family", [(1.08, "trot"), (1.55, "canter"), (1.85, "gallop"), (2.7, "unusual canter")])
def test_the_gait_sequence_emerges_in_each_engine(engine, speed, family):
    """Seeds 0 and 1 at the main job's speeds give the Bullet main job's gait family; k2 = 0 trots there."""
    from gaitsim.analysis.gaits import FAMILY
    for seed in (0, 1):
        for k2, want in ((0.07, family), (0.0, "trot")):
            r = run_episode(load_config(MODEL, ["duration=20", "analysis.warmup=5", f"speed={speed}", f"seed={seed}",
                                                f"feedback.k2={k2}", f"physics.engine={engine[0]}"]))
            row = summarize(r.traces, r.attrs())
            assert r.status == "ok" and row["steady"], (speed, seed, k2, row["gait"])
            assert FAMILY.get(row["gait"], row["gait"]) == want, (speed, seed, k2, row["gait"])


def test_the_missing_package_is_a_clear_error(engine, monkeypatch):
    name, make = engine
    package = ENGINES[name][0]
    monkeypatch.setitem(sys.modules, package, None)   # importing it now raises ImportError
    with pytest.raises(ConfigError, match=rf"physics.engine: {name} needs the {package} package.*pip install"):
        make(_cfg(name))


def test_a_urdf_with_a_revolute_knee_is_refused_as_in_bullet(engine, tmp_path):
    """A knee of the wrong type would run another mechanism; every engine's body refuses it with Body's words."""
    from gaitsim.model import bundled_urdf
    name, make = engine
    tree = ET.parse(bundled_urdf())
    next(j for j in tree.getroot().iter("joint") if j.get("name") == "LH_knee").set("type", "revolute")
    bad = tmp_path / "q.urdf"
    bad.write_text(ET.tostring(tree.getroot(), encoding="unicode"))
    with pytest.raises(ConfigError, match=r"q.urdf: wrong joint types \(LH_knee is revolute\)"):
        make(_cfg(name, model={"urdf": str(bad)}))
