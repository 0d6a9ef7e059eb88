"""The third physics engine (``physics.engine: dart``, gaitsim/body_dart.py): ODE's collision detector and LCP
routine with rigid contact; its own settings. What it shares with the second engine (the body read and driven as in
Bullet, the paper's mechanism) is in tests/test_engines.py.

The test dependencies install dartpy (pyproject.toml), so CI runs these; without it they are skipped."""
import numpy as np
import pytest

from gaitsim import run_episode
from gaitsim.analysis import summarize
from gaitsim.config import ConfigError, config_from_dict, load_config
from tests.conftest import ROOT

dartpy = pytest.importorskip("dartpy")
from gaitsim.body_dart import DartBody  # noqa: E402  (needs dartpy)

MODEL = ROOT / "configs" / "model.yaml"


def _cfg(**extra):
    return config_from_dict({"physics": {"engine": "dart"}, **extra})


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
