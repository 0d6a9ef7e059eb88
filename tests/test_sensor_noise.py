"""feedback.load_noise: the load sensors' noise (gaitsim.sensor_noise)."""
import numpy as np
import pytest

from gaitsim.config import ConfigError, load_config
from gaitsim.episode import run_episode
from gaitsim.sensor_noise import LoadNoise, noise_params, noise_step
from tests.conftest import ROOT

CFG = ROOT / "configs" / "smoke.yaml"


def _series(sigma, tau, dt=0.0005, n=40_000, seed=3):
    noise = LoadNoise(sigma, tau, dt, seed)
    return np.array([noise.add((0.0,) * 4) for _ in range(n)])


def test_the_process_has_the_asked_deviation_and_correlation_time():
    sigma, tau, dt = 2.0, 0.01, 0.0005
    x = _series(sigma, tau, dt)
    assert np.allclose(x.std(axis=0), sigma, rtol=0.15)          # 40,000 steps = 2,000 correlation times
    assert np.all(np.abs(x.mean(axis=0)) < 0.2 * sigma)           # zero mean: no bias added to the load
    lag = int(round(tau / dt))
    r = np.mean([np.corrcoef(x[:-lag, i], x[lag:, i])[0, 1] for i in range(4)])
    assert r == pytest.approx(np.exp(-1.0), abs=0.08)             # correlation e^-1 one tau later
    assert np.all(np.abs(np.corrcoef(x.T) - np.eye(4)) < 0.1)     # the four feet independent


def test_white_noise_has_no_memory():
    x = _series(1.0, 0.0, n=20_000)
    assert noise_params(1.0, 0.0, 0.0005).decay == 0.0
    assert abs(np.corrcoef(x[:-1, 0], x[1:, 0])[0, 1]) < 0.05
    assert x[:, 0].std() == pytest.approx(1.0, rel=0.05)


def test_a_step_is_pure():
    p = noise_params(2.0, 0.01, 0.0005)
    assert noise_step((1.0, 0.0, -1.0, 0.0), (0.0,) * 4, p) == (p.decay, 0.0, -p.decay, 0.0)


def _episode(*overrides):
    return run_episode(load_config(CFG, ["duration=1.0", *overrides])).traces


def test_the_cpg_gets_noisy_loads_while_the_record_keeps_the_physical_force():
    sigma = 3.0
    d = _episode(f"feedback.load_noise={sigma}", "seed=2")
    err = d["legs/load_feedback"] - d["legs/load"]
    # record samples average 4 physics steps of a 10 ms-correlated noise: its deviation barely shrinks
    assert np.allclose(err.std(axis=0), sigma, rtol=0.35)
    again = _episode(f"feedback.load_noise={sigma}", "seed=2")
    for key in ("legs/load_feedback", "body/pitch", "cpg/flexor"):
        assert np.array_equal(d[key], again[key]), key                # same seed, same noise, same traces
    other = _episode(f"feedback.load_noise={sigma}", "seed=3")
    assert not np.array_equal(err, other["legs/load_feedback"] - other["legs/load"])


def test_without_noise_the_cpg_gets_the_physical_force():
    d = _episode()
    # equal to rounding: the unfiltered load is computed as f + 1 * (load - f)
    np.testing.assert_allclose(d["legs/load_feedback"], d["legs/load"], rtol=0, atol=1e-9)
    assert d["legs/load"].max() > 10.0                                # the feet are loaded in that second


def test_a_negative_deviation_is_refused_by_name():
    with pytest.raises(ConfigError, match="feedback.load_noise"):
        load_config(CFG, ["feedback.load_noise=-1"])


def test_without_load_feedback_the_noise_changes_nothing():
    """-k2 x (load + noise) is 0 at k2 = 0: the noise reaches the body only through eq. (1)
    (the main job's k2 = 0 half repeats bit for bit with 2 N of noise, docs/reproduction.md)."""
    quiet = _episode("feedback.k2=0")
    noisy = _episode("feedback.k2=0", "feedback.load_noise=3")
    for key in ("body/pitch", "body/x", "cpg/flexor", "legs/load"):
        assert np.array_equal(quiet[key], noisy[key]), key
    assert not np.array_equal(noisy["legs/load_feedback"], noisy["legs/load"])   # the CPG did get noise
