"""Body kinematics from recorded traces (gaitsim.analysis.kinematics): the feet where Bullet had them,
and a foot's slide told apart from its rolling."""
from __future__ import annotations

import numpy as np
import pybullet as pb
import pytest

import gaitsim.body as body
from gaitsim.analysis.kinematics import Skeleton, foot_positions, foot_slides, skeleton_of
from gaitsim.config import load_config
from gaitsim.episode import run_episode
from tests.conftest import ROOT


@pytest.fixture(scope="module")
def trot_with_bullet_feet():
    """A 4 s trot at 1.08 m/s target recorded at every physics step, with Bullet's own foot centres."""
    seen = []
    sense = body.Body.sense

    def sense_and_log(self):
        seen.append([pb.getLinkState(self.robot, f, computeForwardKinematics=1, physicsClientId=self.client)[4]
                     for f in self.feet])
        return sense(self)

    body.Body.sense = sense_and_log
    try:
        res = run_episode(load_config(ROOT / "configs" / "model.yaml",
                                      ["duration=4", "speed=1.08", "physics.record_rate=2000"]))
    finally:
        body.Body.sense = sense
    return res.traces, res.attrs(), np.array(seen)


def test_feet_from_traces_are_where_bullet_had_them(trot_with_bullet_feet):
    traces, attrs, bullet = trot_with_bullet_feet
    feet = foot_positions(traces, skeleton_of(attrs))
    n = len(traces["time"])
    assert bullet.shape[0] >= n
    # rows are sensed at every step here; x and z of each foot's centre, to a micrometre
    assert np.abs(feet[..., 0] - bullet[:n, :, 0]).max() < 1e-6
    assert np.abs(feet[..., 1] - bullet[:n, :, 2]).max() < 1e-6


def test_feet_in_contact_sit_one_radius_above_the_ground(trot_with_bullet_feet):
    traces, attrs, _ = trot_with_bullet_feet
    sk = skeleton_of(attrs)
    z = foot_positions(traces, sk)[..., 1] - sk.foot_radius
    contact = traces["legs/contact"].astype(bool)
    assert np.percentile(np.abs(z[contact]), 95) < 1e-3
    assert np.median(z[~contact]) > 0.01


def _one_leg_traces(centre_x: np.ndarray, angle: np.ndarray, radius: float) -> tuple[dict, Skeleton]:
    """A body whose one leg (hip at the centre of mass, length 0.2 m, body level) sweeps by ``angle``,
    its torso placed so that the foot centre is at ``centre_x``; the foot on the ground throughout."""
    length = 0.2
    t = np.linspace(0, 0.2, len(angle))
    traces = {"time": t, "body/pitch": np.zeros_like(t), "body/z": np.full_like(t, length * 0.9),
              "body/x": centre_x - length * np.sin(angle),
              "legs/hip_angle": angle[:, None], "legs/length": np.full((len(t), 1), length),
              "legs/contact": np.ones((len(t), 1), bool)}
    return traces, Skeleton(hips={"LF": (0.0, 0.0)}, torso_centre=(0.0, 0.0), torso_length=0.5,
                            torso_height=0.06, foot_radius=radius)


def test_a_rolling_foot_has_not_slid_and_a_dragged_one_has(monkeypatch):
    import gaitsim.analysis.kinematics as kin
    monkeypatch.setattr(kin, "LEGS", ("LF",))
    angle = np.linspace(0.4, -0.4, 101)                   # the leg sweeps back by 0.8 rad
    r = 0.01
    rolling = r * (angle[0] - angle)                        # the centre of a rolling sphere moves forward
    traces, sk = _one_leg_traces(rolling, angle, r)
    (c,) = foot_slides(traces, sk)
    assert c["slide"] == pytest.approx(0.0, abs=1e-12)
    drag = np.where(np.arange(101) > 80, 0.02 * (np.arange(101) - 80) / 20, 0.0)   # 2 cm over the last 20%
    traces, sk = _one_leg_traces(rolling + drag, angle, r)
    (c,) = foot_slides(traces, sk)
    assert c["slide"] == pytest.approx(0.02, abs=1e-9)
    assert c["slide_late"] == pytest.approx(0.02, abs=1e-9)


def test_a_file_without_its_urdf_gets_the_configs_body(trot_with_bullet_feet):
    _, attrs, _ = trot_with_bullet_feet
    stored = skeleton_of(attrs)
    assert stored.hips["LF"] == pytest.approx((0.12, 0.0)) and stored.foot_radius == pytest.approx(0.01)
    assert skeleton_of({"config": attrs["config"]}) == stored      # older files carry no urdf_text


def test_summary_names_the_medium_trots_foot_drag(trot_with_bullet_feet):
    """The 1.08 m/s trot's feet are dragged forward at the end of each stance (1-2 cm): the summary's
    foot_slide_* say so, as the medians of foot_slides after the warm-up."""
    from gaitsim.analysis import summarize
    from gaitsim.analysis.summary import _analysis_config
    traces, attrs, _ = trot_with_bullet_feet
    a = _analysis_config(attrs)
    a.warmup = 3.0
    row = summarize(traces, attrs, a)
    slides = foot_slides(traces, skeleton_of(attrs), t_from=3.0)
    fore = [c["slide"] for c in slides if c["leg"] in (0, 1)]
    hind = [c["slide"] for c in slides if c["leg"] in (2, 3)]
    assert row["foot_slide_fore"] == pytest.approx(np.median(fore))
    assert row["foot_slide_hind"] == pytest.approx(np.median(hind))
    assert 0.005 < row["foot_slide_fore"] < 0.05 and 0.005 < row["foot_slide_hind"] < 0.05
