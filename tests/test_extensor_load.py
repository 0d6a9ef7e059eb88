"""studies/extensor_load.py: its wrapped controller step feeds the CPG the last commanded knee force."""
import sys

import numpy as np

import gaitsim.episode as episode
from gaitsim.config import load_config
from gaitsim.controller import control_step
from tests.conftest import ROOT

sys.path.insert(0, str(ROOT / "studies"))
import extensor_load as ex  # noqa: E402

CFG = ROOT / "configs" / "smoke.yaml"


def test_the_load_fed_back_is_the_previous_steps_extending_knee_force():
    """Recorded at every physics step, the load fed to the CPG is the positive part of the knee force
    commanded one step earlier (zero before the first command), not the foot's contact force."""
    cfg = load_config(CFG, ["duration=0.6"])
    cfg = load_config(CFG, ["duration=0.6", f"physics.record_rate={1 / cfg.physics.timestep}"])
    episode.control_step = ex.extensor_step()
    try:
        d = episode.run_episode(cfg).traces
    finally:
        episode.control_step = control_step
    fb, knee, foot = d["legs/load_feedback"], d["legs/knee_force"], d["legs/load"]
    assert len(np.unique(np.round(np.diff(d["time"]), 9))) == 1   # one sample per physics step
    assert np.array_equal(fb[0], np.zeros(4))
    # to rounding: the controller's (unit) low-pass computes f + 1.0 * (x - f)
    np.testing.assert_allclose(fb[1:], np.maximum(knee[:-1], 0.0), rtol=0, atol=1e-9)
    assert (knee < 0).any() and (knee > 0).any()    # the clip acts: swing legs retract
    assert not np.allclose(fb, foot, atol=1.0)
