"""studies/similar_body.py: the shipped model made twice as large by dynamic similarity."""
import math
import sys

import yaml

from tests.conftest import ROOT

sys.path.insert(0, str(ROOT / "studies"))
import similar_body as sb  # noqa: E402


def test_the_committed_x2_configs_are_what_the_study_writes():
    assert yaml.safe_load((ROOT / "studies" / "model_x2.yaml").read_text()) == sb.scaled_model(2.0)
    assert yaml.safe_load((ROOT / "studies" / "paper_x2.yaml").read_text()) == sb.scaled_sweep(2.0, "model_x2.yaml")
    assert (yaml.safe_load((ROOT / "studies" / "held_out_seeds_x2.yaml").read_text())
            == sb.scaled_sweep(2.0, "model_x2.yaml", sb.HELD_OUT))


def test_the_body_twice_as_large_trots_sqrt2_faster_with_sqrt2_longer_strides():
    """Froude similarity, measured: the same trot (k2 = 0), its speed and stride period x sqrt(2)."""
    rows = [sb.one(dict(scale=sc, target=1.08, seed=0, k2=0.0, duration=8.0)) for sc in (1.0, 2.0)]
    small, large = rows
    assert small["gait"] == large["gait"] == "trot"
    assert abs(large["speed"] / small["speed"] - math.sqrt(2)) < 0.01 * math.sqrt(2)
    assert abs(large["stride_period"] / small["stride_period"] - math.sqrt(2)) < 0.01 * math.sqrt(2)
    assert abs(large["pitch_amplitude"] - small["pitch_amplitude"]) < 0.1 * small["pitch_amplitude"]  # angles stay
