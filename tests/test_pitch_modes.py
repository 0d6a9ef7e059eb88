"""studies/pitch_modes.py: the decay factor per stride read from a kick's excess (gap 1's instrument)."""
import sys

import numpy as np
import pytest

from tests.conftest import ROOT

sys.path.insert(0, str(ROOT / "studies"))
import pitch_modes  # noqa: E402


@pytest.mark.parametrize("factor", [0.5, 0.9, 1.05])
def test_a_geometric_excess_gives_its_factor_back(factor):
    # index 0 is the kick's own stride, which the fit leaves out (it holds only part of the kick)
    excess = np.r_[0.3, 1e-3 * factor ** np.arange(12)]
    assert pitch_modes.decay_per_stride(excess) == pytest.approx(factor, rel=1e-9)


def test_strides_under_the_floor_are_left_out_and_too_few_give_zero():
    excess = np.r_[0.3, 1e-3 * 0.7 ** np.arange(12)]
    excess[5:] = 1e-7                                    # the kick gone below the floor after 4 strides
    assert pitch_modes.decay_per_stride(excess) == pytest.approx(0.7, rel=1e-9)
    assert pitch_modes.decay_per_stride(np.r_[0.3, 1e-3, 1e-7, 1e-7, 1e-7]) == 0.0


def test_the_engine_override_reaches_every_run(monkeypatch):
    seen = []
    monkeypatch.setattr("gaitsim.load_config", lambda path, overrides: seen.append(list(overrides)) or overrides)

    class Failed:
        status = "fell"
    monkeypatch.setattr("gaitsim.run_episode", lambda cfg: Failed())
    row = pitch_modes.one(dict(body="shipped", target=1.08, extra=("physics.engine=mujoco",)))
    assert row["status"] == "fell/fell"
    assert len(seen) == 2 and all("physics.engine=mujoco" in o for o in seen)
    assert any("perturbation.pitch_rate=0.5" in o for o in seen)
