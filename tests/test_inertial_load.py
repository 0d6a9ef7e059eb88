"""studies/inertial_load.py: a ramp's binned acceleration and the load shift predicted from it."""
import sys

from gaitsim import run_episode
from gaitsim.config import load_config
from tests.conftest import ROOT

sys.path.insert(0, str(ROOT / "studies"))
import inertial_load as il  # noqa: E402


def test_a_deceleration_is_binned_with_its_measured_rate_and_a_fore_load_prediction(tmp_path):
    """Slowing at 0.3 m/s^2 from 1.0 to 0.5 m/s: the bins the ramp crosses read a deceleration near that rate
    and a negative predicted hind-minus-fore load 2 m a h / L (the fore feet loaded); the bin of the final
    hold at 0.5 m/s reads none."""
    cfg = load_config(ROOT / "configs" / "model.yaml", [
        "speed={start: 1.0, end: 0.5, accel: 0.3, hold: 3}", "duration=7", "analysis.warmup=3"])
    path = run_episode(cfg).save(tmp_path / "decel.h5")
    rows = il.bin_rows(path)
    assert {r["kind"] for r in rows} == {"decel"}
    mass, spacing = il.body_constants(cfg)
    assert abs(mass - 7.0) < 1e-9 and abs(spacing - 0.24) < 1e-9
    by_bin = {r["bin"]: r for r in rows}
    for b in ("0.6-0.8", "0.8-1.0"):                      # measured: -0.25 and -0.22 m/s^2
        r = by_bin[b]
        assert -0.45 < r["accel"] < -0.15, r
        assert r["predicted"] < 0 and abs(r["predicted"] - 2 * mass * r["accel"] * 0.18 / spacing) < 1.0, r
    assert abs(by_bin["0.4-0.6"]["accel"]) < 0.05        # the hold at the end speed
