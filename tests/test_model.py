"""The shipped URDF: masses, the planar lock, standing loads."""
import math
import xml.etree.ElementTree as ET

import pytest

from gaitsim._quiet import pybullet as pb
from gaitsim.body import Body
from gaitsim.config import config_from_dict
from gaitsim.model import DUMMY_MASS, Geometry, bundled_urdf, generated_urdf, quadruped_urdf
from gaitsim.sweep import config_hash
from tests.conftest import standing_loads

URDFS = sorted((bundled_urdf().parents[1]).glob("*/*.urdf"))


def test_shipped_urdf_is_generated_from_geometry():
    assert bundled_urdf().read_text() == quadruped_urdf(Geometry())


def _cfg(**kw):
    return config_from_dict({"duration": 1.0, **kw})


def test_model_geometry_builds_the_variant_body():
    """`model.geometry` loads quadruped_urdf(Geometry(changes)); the hips sit where it says; it steps."""
    cfg = _cfg(model={"geometry": {"hip_x": 0.15}})
    path = cfg.urdf_path()
    assert path.read_text() == quadruped_urdf(Geometry(hip_x=0.15)) != bundled_urdf().read_text()
    assert generated_urdf(Geometry(hip_x=0.15)) == path            # the same body, the same file
    hips = {j.get("name"): float(j.find("origin").get("xyz").split()[0])
            for j in ET.parse(path).getroot().iter("joint") if j.get("name", "").endswith("_hip")}
    assert hips == {"LF_hip": 0.15, "RF_hip": 0.15, "LH_hip": -0.15, "RH_hip": -0.15}
    with Body(cfg) as body:   # it loads (the 7.0 kg and joint checks pass) and stands on its feet
        body.reset(body.standing_height(0.12), 0.0, 0.0, 0.0, 0.12)
        for _ in range(200):
            body.step()
        assert sum(body.sense().load) == pytest.approx(7.0 * 9.81, rel=0.05)
    other = _cfg(model={"geometry": {"hip_x": 0.18}})
    assert len({config_hash(_cfg()), config_hash(cfg), config_hash(other)}) == 3
    assert config_hash(cfg) == config_hash(_cfg(model={"geometry": {"hip_x": 0.15}}))


@pytest.mark.parametrize("urdf", URDFS, ids=lambda p: p.parent.name)
def test_urdf_masses_match_paper(urdf):
    links = {l.get("name"): float(l.find("inertial/mass").get("value"))
             for l in ET.parse(urdf).getroot().iter("link") if l.find("inertial") is not None}
    assert links["torso"] == pytest.approx(4.0)
    for leg in ("LF", "RF", "LH", "RH"):
        assert links[f"{leg}_upper"] == pytest.approx(0.5)
        assert links[f"{leg}_lower"] == pytest.approx(0.2)
        assert links[f"{leg}_foot"] == pytest.approx(0.05)
    dummies = [m for n, m in links.items() if n.startswith("base_")]
    assert sum(links.values()) - sum(dummies) == pytest.approx(7.0)
    assert all(m <= DUMMY_MASS for m in dummies)


def test_planar_lock_keeps_y_roll_yaw_zero():
    """Push the torso hard off-plane and spin it: it stays in the x-z plane."""
    with Body(_cfg()) as body:
        body.reset(0.3, 0.2, 1.0, 0.3, 0.12)
        c, r = body.client, body.robot
        for i in range(2000):
            pb.applyExternalForce(r, body.torso, [50, 80, 30], [0.1, 0.05, 0], pb.WORLD_FRAME, physicsClientId=c)
            pb.applyExternalTorque(r, body.torso, [10, 5, 7], pb.WORLD_FRAME, physicsClientId=c)
            body.actuate([1, -1, 2, -2], [5, 0, -5, 10])
            body.step()
            if i % 100 == 0:
                pos, orn = pb.getLinkState(r, body.torso, physicsClientId=c)[4:6]
                m = pb.getMatrixFromQuaternion(orn)  # row-major 3x3
                # the torso's y axis stays the world's y axis: no roll, no yaw (any pitch)
                assert abs(pos[1]) < 1e-9 and abs(m[4] - 1.0) < 1e-9 and abs(m[1]) < 1e-9 and abs(m[7]) < 1e-9


def test_standing_loads_sum_to_weight():
    """Held by stance PD with the CPG off, the four foot loads carry m*g within 2%."""
    cfg = _cfg()
    with Body(cfg) as body:
        loads = standing_loads(body, cfg)
        total = sum(loads)
        weight = 7.0 * cfg.physics.gravity
        assert total == pytest.approx(weight, rel=0.02)
        assert all(l > 0.15 * weight for l in loads)  # every foot carries some of it


def test_urdf_with_wrong_mass_is_rejected(tmp_path):
    from gaitsim.config import ConfigError
    bad = tmp_path / "heavy.urdf"
    bad.write_text(quadruped_urdf(Geometry(torso_mass=5.0)))
    with pytest.raises(ConfigError, match="total mass"):
        Body(config_from_dict({"model": {"urdf": str(bad)}}))


@pytest.mark.parametrize("com_x, pitch", [(0.0, 0.1), (0.0, -0.1), (0.03, -0.1), (0.03, 0.1), (-0.03, -0.1)])
def test_standing_height_puts_the_lowest_foot_on_the_ground(com_x, pitch):
    """With the torso pitched and its centre of mass off the hips' midpoint (fore and hind hips at
    different |x|), no foot starts inside the ground and the lowest is within a millimetre of it (the
    legs, at hip angle 0, lean with the torso: L (1 - cos p) = 0.75 mm at 0.1 rad, see standing_height)."""
    cfg = _cfg(model={"geometry": {"com_x": com_x}})
    with Body(cfg) as body:
        body.reset(body.standing_height(0.15, 0.0, pitch), pitch, 0.0, 0.0, 0.15)
        c = body.client
        lows = [pb.getLinkState(body.robot, f, computeForwardKinematics=1, physicsClientId=c)[4][2]
                - body.foot_radius for f in body.feet]
        assert -1e-6 < min(lows) < 0.15 * (1 - math.cos(pitch)) + 1e-6, lows
