"""The third physics engine (``physics.engine: dart``, gaitsim/body_dart.py): ODE's collision detector and LCP
solver with rigid contact; the same body, sensed and driven as in Bullet.

The test dependencies install dartpy (pyproject.toml), so CI runs these; without it they are skipped."""
import sys

import numpy as np
import pytest

from gaitsim import run_episode
from gaitsim.analysis import summarize
from gaitsim.body import Body
from gaitsim.config import ConfigError, config_from_dict, load_config
from tests.conftest import ROOT, standing_loads

dartpy = pytest.importorskip("dartpy")
from gaitsim.body_dart import DartBody  # noqa: E402  (needs dartpy)

URDFS = sorted((ROOT / "urdf").glob("*/*.urdf"))
MODEL = ROOT / "configs" / "model.yaml"


def _cfg(**extra):
    return config_from_dict({"physics": {"engine": "dart"}, **extra})


@pytest.mark.parametrize("urdf", URDFS, ids=lambda p: p.parent.name)
def test_every_shipped_urdf_loads_and_steps_in_dart(urdf, capfd):
    """Each shipped body loads in DART, weighs the paper's 7.0 kg and steps 1 s without a NaN and without a
    word from DART (its C++ warnings go to the terminal, not to Python's warnings)."""
    cfg = load_config(MODEL, ["duration=1", "physics.engine=dart", f"model.urdf={urdf}"])
    r = run_episode(cfg)
    assert r.status == "ok", r.reason
    for k, v in r.traces.items():
        if v.dtype.kind == "f":
            assert np.isfinite(v).all(), k
    out, err = capfd.readouterr()
    said = (out + err).lower()
    assert "warning" not in said and "error" not in said, out + err


def test_dart_reads_the_body_as_bullet_does():
    """Mass, the leg's length at knee slider 0, the foot and the standing height come out the same in both engines."""
    cfg = _cfg()
    with Body(cfg) as b, DartBody(cfg) as d:
        assert d.total_mass() == pytest.approx(b.total_mass(), abs=1e-9)
        assert d.min_leg_length == pytest.approx(b.min_leg_length, abs=1e-6)   # Bullet: float32
        assert d.foot_radius == pytest.approx(b.foot_radius, abs=1e-12)
        for pitch in (-0.1, 0.0, 0.1):
            assert d.standing_height(0.19, 0.2, pitch) == pytest.approx(b.standing_height(0.19, 0.2, pitch), abs=1e-12)
        d.reset(0.3, 0.05, 0.4, 0.2, 0.15)
        b.reset(0.3, 0.05, 0.4, 0.2, 0.15)
        sd, sb = d.sense(), b.sense()
        for name in ("x", "z", "pitch", "vx", "pitch_rate", "hip", "length"):
            assert np.allclose(getattr(sd, name), getattr(sb, name), atol=1e-9), name
        for body in (d, b):   # one step in the air: the same free fall, and no foot touches 0.3 m up
            body.actuate([0] * 4, [0] * 4)
            body.step()
        sd, sb = d.sense(), b.sense()
        for name in ("z", "vx", "pitch_rate", "hip_rate", "length_rate"):
            assert np.allclose(getattr(sd, name), getattr(sb, name), atol=1e-6), name
        assert sd.load == (0.0,) * 4


def test_each_load_belongs_to_its_own_leg_as_in_bullet():
    """Standing under a 5 N m nose-down torque on the body, the fore feet carry more than the hind ones, leg for leg as
    in Bullet: a foot mapped to the wrong leg would swap fore and hind loads."""
    cfg = _cfg()
    loads = {}
    for make in (Body, DartBody):
        with make(cfg) as body:
            st = cfg.pd.stance
            body.reset(body.standing_height(st.length_target), 0.0, 0.0, 0.0, st.length_target)
            for _ in range(3000):
                s = body.sense()
                body.actuate([-20 * h - 1.0 * w for h, w in zip(s.hip, s.hip_rate)],
                             [st.length_kp * (st.length_target - l) - st.length_kd * v
                              for l, v in zip(s.length, s.length_rate)], pitch_torque=5.0)
                body.step()
            loads[make.__name__] = np.array(body.sense().load)
    from gaitsim import LEGS
    fore = [i for i, leg in enumerate(LEGS) if leg.endswith("F")]
    hind = [i for i, leg in enumerate(LEGS) if leg.endswith("H")]
    for name, l in loads.items():
        assert l[fore].min() > l[hind].max() + 5.0, (name, l)
    assert np.allclose(loads["DartBody"], loads["Body"], rtol=0.02), loads


def test_dart_enforces_the_hip_limit_as_bullet_does():
    """In the air, a hip driven forward by 5 N m stops at the URDF's 1.6 rad limit (within 0.1 rad, as Bullet's)."""
    cfg = _cfg()
    with DartBody(cfg) as body:
        body.reset(1.0, 0.0, 0.0, 0.0, 0.15)
        for _ in range(2000):
            body.actuate([5.0, 0.0, 0.0, 0.0], [0.0] * 4)
            body.step()
        hip = body.sense().hip[0]
    assert 1.5 < hip < 1.7


def test_dart_standing_loads_sum_to_weight():
    """Held by the stance PD with the CPG off, the four foot loads carry m*g within 1% (as in Bullet)."""
    cfg = _cfg()
    with DartBody(cfg) as body:
        loads = standing_loads(body, cfg)
    weight = 7.0 * cfg.physics.gravity
    assert sum(loads) == pytest.approx(weight, rel=0.01)
    assert all(l > 0.15 * weight for l in loads)


def test_dart_friction_is_the_product_as_in_bullet():
    """Pushed hard enough to slide, the feet's friction force is (foot x ground) times their load, whichever of the
    two coefficients is the smaller (DART's own rule would take one of them)."""
    for foot, ground in ((0.5, 0.8), (0.8, 0.5)):
        cfg = _cfg(physics={"engine": "dart", "foot_friction": foot, "ground_friction": ground})
        with DartBody(cfg) as body:
            st = cfg.pd.stance
            body.reset(body.standing_height(st.length_target), 0.0, 0.0, 0.0, st.length_target)
            for i in range(2000):
                s = body.sense()
                body.actuate([-50 * h - 1.0 * w for h, w in zip(s.hip, s.hip_rate)],
                             [3000 * (st.length_target - l) - 40 * v for l, v in zip(s.length, s.length_rate)],
                             push=200.0 if i > 1000 else 0.0)
                body.step()
            forces = [c.force for c in body.world.getLastCollisionResult().getContacts()]
        assert sum(f[0] for f in forces) / sum(f[2] for f in forces) == pytest.approx(-foot * ground, rel=1e-6)


def test_a_push_acts_for_its_step_only_and_moves_the_body_as_in_bullet():
    """In the air, a 7 N push for one step: both engines give the same articulated response, then it coasts."""
    cfg = _cfg()
    runs = []
    for make in (Body, DartBody):
        with make(cfg) as body:
            body.reset(1.0, 0.0, 0.0, 0.0, 0.15)
            vx = []
            for i in range(5):
                body.actuate([0] * 4, [0] * 4, push=7.0 if i == 0 else 0.0)
                body.step()
                vx.append(body.sense().vx)
        runs.append(np.array(vx))
    bullet, dart = runs
    assert np.allclose(dart, bullet, rtol=1e-6)
    assert np.allclose(dart[1:], dart[0], rtol=1e-6)


def test_dart_episode_is_reproducible_and_says_its_engine():
    cfg = load_config(MODEL, ["duration=1", "physics.engine=dart", "speed=1.08"])
    a, b = run_episode(cfg), run_episode(cfg)
    for k in a.traces:
        assert np.array_equal(a.traces[k], b.traces[k]), k
    other = run_episode(load_config(MODEL, ["duration=1", "physics.engine=dart", "speed=1.08", "seed=1"]))
    assert not np.array_equal(a.traces["cpg/flexor"], other.traces["cpg/flexor"])
    assert a.physics["engine"] == "dart" and a.physics["fixed_time_step"] == cfg.physics.timestep
    assert a.physics["dartpy_version"] == dartpy.__version__
    assert a.physics["collision_detector"] == "ode" and a.physics["lcp_solver"] == "DantzigBoxedLcpSolver"
    assert a.physics["lcp_fallback"] == "PgsBoxedLcpSolver"


def test_slow_walk_needs_load_feedback_in_dart_too():
    """The paper's mechanism in the third engine: at 0.23 m/s, seed 1, k2 = 0.07 walks and k2 = 0 trots."""
    def gait(*o):
        r = run_episode(load_config(MODEL, ["duration=16", "analysis.warmup=5", "speed=0.23", "seed=1",
                                            "physics.engine=dart", *o]))
        assert r.status == "ok", r.reason
        return summarize(r.traces, r.attrs())
    with_fb, without = gait("feedback.k2=0.07"), gait("feedback.k2=0")
    assert without["gait"] == "trot" and without["steady"]
    assert with_fb["gait"] in ("LS-walk", "DS-walk") and with_fb["steady"]
    assert abs(with_fb["lag1"]) > 0.05 and abs(without["lag1"]) < 0.05


@pytest.mark.slow
@pytest.mark.parametrize("speed, family", [(1.08, "trot"), (1.55, "canter"), (1.85, "gallop"), (2.7, "unusual canter")])
def test_the_gait_sequence_emerges_in_dart(speed, family):
    """Seeds 0 and 1 at the main job's speeds give the Bullet main job's gait family; k2 = 0 trots there."""
    from gaitsim.analysis.gaits import FAMILY
    for seed in (0, 1):
        for k2, want in ((0.07, family), (0.0, "trot")):
            r = run_episode(load_config(MODEL, ["duration=20", "analysis.warmup=5", f"speed={speed}", f"seed={seed}",
                                                f"feedback.k2={k2}", "physics.engine=dart"]))
            row = summarize(r.traces, r.attrs())
            assert r.status == "ok" and row["steady"], (speed, seed, k2, row["gait"])
            assert FAMILY.get(row["gait"], row["gait"]) == want, (speed, seed, k2, row["gait"])


@pytest.mark.slow
def test_the_medium_trot_flies_in_mujoco_only():
    """Gap 7 (docs/reproduction.md): at 1.08 m/s, seed 0, k2 = 0.07, Bullet and DART (rigid contact) trot with a
    duty factor of about 0.56 and no flight; MuJoCo (soft contact) trots with flight."""
    rows = {}
    for engine in ("pybullet", "dart", "mujoco"):
        r = run_episode(load_config(MODEL, ["duration=12", "analysis.warmup=5", "speed=1.08", "seed=0",
                                            f"physics.engine={engine}"]))
        rows[engine] = summarize(r.traces, r.attrs())
        assert rows[engine]["gait"] == "trot", engine
    for engine in ("pybullet", "dart"):
        assert rows[engine]["flight_fraction"] == 0.0 and rows[engine]["duty_factor"] > 0.54, engine
    assert rows["mujoco"]["flight_fraction"] > 0.01 and rows["mujoco"]["duty_factor"] < 0.5


def test_dartpy_missing_is_a_clear_error(monkeypatch):
    monkeypatch.setitem(sys.modules, "dartpy", None)   # import dartpy now raises ImportError
    with pytest.raises(ConfigError, match=r"physics.engine: dart needs the dartpy package.*pip install"):
        DartBody(_cfg())


@pytest.mark.parametrize("settings, key, words", [
    ({"contact_stiffness": 1e5, "contact_damping": 300}, "contact_stiffness", "rigid contact only"),
    ({"solver_iterations": 20}, "solver_iterations", "without iterations"),
    ({"mujoco_contact_timeconst": 0.004}, "mujoco_contact_timeconst", "MuJoCo setting; engine is dart.*rigid only"),
])
def test_a_setting_dart_cannot_honour_is_rejected(tmp_path, settings, key, words):
    bad = tmp_path / "bad.yaml"
    bad.write_text("physics:\n  engine: dart\n" + "".join(f"  {k}: {v}\n" for k, v in settings.items()))
    with pytest.raises(ConfigError, match=rf"bad.yaml.*physics.{key}.*{words}"):
        load_config(bad)


def test_a_urdf_with_a_revolute_knee_is_refused_as_in_bullet(tmp_path):
    """A knee of the wrong type would run another mechanism; DART's body refuses it with Body's words."""
    import xml.etree.ElementTree as ET
    from gaitsim.model import bundled_urdf
    tree = ET.parse(bundled_urdf())
    next(j for j in tree.getroot().iter("joint") if j.get("name") == "LH_knee").set("type", "revolute")
    bad = tmp_path / "q.urdf"
    bad.write_text(ET.tostring(tree.getroot(), encoding="unicode"))
    with pytest.raises(ConfigError, match=r"q.urdf: wrong joint types \(LH_knee is revolute\)"):
        DartBody(_cfg(model={"urdf": str(bad)}))


def test_an_unreadable_urdf_is_a_config_error(tmp_path):
    bad = tmp_path / "q.urdf"
    bad.write_text("<robot name='x'><link name='a'></robot")
    with pytest.raises(ConfigError, match=r"q.urdf: DART cannot read it as a URDF"):
        DartBody(_cfg(model={"urdf": str(bad)}))


def test_the_ground_has_no_edge():
    """Standing 500 m from the start (a 2.7 m/s episode covers 54 m in 20 s) the feet still carry m*g."""
    cfg = _cfg()
    with DartBody(cfg) as body:
        st = cfg.pd.stance
        body.reset(body.standing_height(st.length_target), 0.0, 0.0, 0.0, st.length_target)
        q = body.skeleton.getPositions()
        q[body.dof["base_x"]] = 500.0
        body.skeleton.setPositions(q)
        for _ in range(2000):
            s = body.sense()
            body.actuate([-20 * h - 1.0 * w for h, w in zip(s.hip, s.hip_rate)],
                         [st.length_kp * (st.length_target - l) - st.length_kd * v
                          for l, v in zip(s.length, s.length_rate)])
            body.step()
        s = body.sense()
    assert s.x == pytest.approx(500.0, abs=0.01)
    assert sum(s.load) == pytest.approx(7.0 * cfg.physics.gravity, rel=0.01)
