"""studies/decel_history_figure.py: the walk a deceleration ends in, and its slow trot's lags."""
import sys

from tests.conftest import ROOT

sys.path.insert(0, str(ROOT / "studies"))
import decel_history_figure as dh  # noqa: E402


def _strides(*runs):
    """A timeline from (gait, n strides, target speed of the first, lag) runs, speed falling 0.05 per stride."""
    out, v = [], None
    for gait, n, v0, lag in runs:
        v = v0
        for _ in range(n):
            out.append({"gait": gait, "speed_target": v, "lag1": lag, "lag2": lag + 0.01})
            v -= 0.05
    return out


def test_final_walk_is_the_last_run_of_three_or_more_walk_strides():
    tl = _strides(("trot", 5, 1.0, -0.04), ("DS-walk", 3, 0.5, -0.09), ("LS-walk", 2, 0.35, 0.2))
    assert dh.final_walk(tl) == "DS-walk"            # the 2-stride LS run is too short
    assert dh.final_walk(_strides(("trot", 4, 1.0, 0.0))) == "none"


def test_trot_lags_keep_trot_strides_below_the_speed_and_average_the_pairs():
    tl = [{"gait": g, "speed_target": v, "lag1": lag, "lag2": lag + 0.01}
          for g, v, lag in [("trot", 1.2, -0.03), ("trot", 1.05, -0.03), ("R-canter", 1.0, 0.1), ("trot", 0.9, 0.01)]]
    v, lag = dh.trot_lags(tl, below=1.1)
    assert list(v) == [1.05, 0.9]                    # the 1.2 m/s trot and the canter stride left out
    assert abs(lag[0] - (-0.025)) < 1e-12 and abs(lag[1] - 0.015) < 1e-12
