"""studies/sliding_contact.py: a sphere pulled to slide stays on the ground in the rigid engines and is pushed off
it in MuJoCo (one of gap 7's readings, docs/reproduction.md, section 2, a third engine)."""
import sys

import pytest

from tests.conftest import ROOT

sys.path.insert(0, str(ROOT / "studies"))
import sliding_contact  # noqa: E402

NET = 0.5 * 9.81 * (sliding_contact.STEPS * sliding_contact.STEP) ** 2 / 2   # m slid at a net 0.5 g


def test_a_sliding_sphere_stays_down_and_feels_coulomb_friction_in_bullet():
    row = sliding_contact.bullet_sphere()
    assert abs(row["rise_mm"]) < 1e-3 and row["slid_mm"] == pytest.approx(1000 * NET, rel=0.01)


def test_a_sliding_sphere_stays_down_in_dart():
    pytest.importorskip("dartpy")
    row = sliding_contact.dart_sphere()
    assert abs(row["rise_mm"]) < 1e-3 and row["slid_mm"] == pytest.approx(1000 * NET, rel=0.01)


def test_a_sliding_sphere_is_pushed_off_the_ground_in_mujoco():
    pytest.importorskip("mujoco")
    row = sliding_contact.mujoco_sphere(0.002)
    assert row["rise_mm"] > 0.3 and row["up_speed_max"] > 0.05    # while friction still acts (it slides ~98 mm)
    assert row["slid_mm"] == pytest.approx(1000 * NET, rel=0.03)


def test_a_softer_friction_reference_weakens_mujocos_lift_and_keeps_the_feet_loaded():
    """studies/mujoco_friction_ref.py's intervention: the friction directions' own 20 ms reference cuts the sphere's
    lift more than 5-fold; on the body (physics.mujoco_friction_timeconst), the pairs it puts in carry the standing weight
    as MuJoCo's own contacts do."""
    pytest.importorskip("mujoco")
    import mujoco_friction_ref as mfr
    from gaitsim.config import config_from_dict
    from tests.conftest import standing_loads
    assert mfr.sphere_lift(0.02) < 0.2 * mfr.sphere_lift(None)
    assert mfr.sphere_lift(0.002) == pytest.approx(mfr.sphere_lift(None), rel=1e-9)   # pairs alone change nothing
    from gaitsim.body_mujoco import MujocoBody
    loads = {}
    for tc in (None, 0.02):
        cfg = config_from_dict({"physics": {"engine": "mujoco", "mujoco_friction_timeconst": tc}})
        with MujocoBody(cfg) as body:
            assert body.model.npair == (0 if tc is None else 4)
            loads[tc] = standing_loads(body, cfg)
    assert sum(loads[0.02]) == pytest.approx(sum(loads[None]), rel=0.01)
    assert all(l > 10.0 for l in loads[0.02])
