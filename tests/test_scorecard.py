"""studies/scorecard.py: the gaits a ramp established, as the scorecard counts them."""
import sys

from tests.conftest import ROOT

sys.path.insert(0, str(ROOT / "studies"))
import scorecard as sc  # noqa: E402


def _timeline(*runs):
    """A timeline from (gait, n strides) runs, target speed rising 0.05 per stride."""
    out, v = [], 0.2
    for gait, n in runs:
        for _ in range(n):
            out.append({"gait": gait, "speed_target": v})
            v += 0.05
    return out


def test_established_keeps_runs_of_five_strides_and_merges_repeats():
    tl = _timeline(("DS-walk", 6), ("trot", 2), ("DS-walk", 5), ("trot", 9), ("R-canter", 4), ("RT-gallop", 5))
    assert sc.established(tl) == ["DS-walk", "trot", "RT-gallop"]  # the 2-trot and 4-canter runs drop out
