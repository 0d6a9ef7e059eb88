"""The isolated Matsuoka network: it oscillates, with the expected period, in a trot."""
import numpy as np
import pytest

from gaitsim.analysis.events import rising_edges, wrap
from gaitsim.config import CPGConfig
from gaitsim.cpg import CPGWeights, cpg_step, initial_state
from tests.conftest import ROOT


SHIPPED = ROOT / "configs" / "model.yaml"


def simulate(seed=0, seconds=20.0, dt=0.001, c=None):
    c = c or CPGConfig()
    w = CPGWeights(c.ta, c.beta, c.a, c.b, c.c)
    st = initial_state(seed, c.init_noise)
    zero = (0.0,) * 4
    yf = []
    for _ in range(int(seconds / dt)):
        st = cpg_step(st, w, c.s, c.tr, zero, zero, dt)
        yf.append(st.yf)
    return np.arange(len(yf)) * dt, np.array(yf)


def _shipped_cpg() -> CPGConfig:
    import yaml
    return CPGConfig(**yaml.safe_load(SHIPPED.read_text())["cpg"])


# (network, expected period at 0.5 ms): the recovered weights (a = -0.3; model-notes.md: about
# 1.7 s) and the shipped ones (a = -0.4, configs/model.yaml), measured 1.6935 s and 1.828 s
@pytest.mark.parametrize("seed", [0, 1, 2])
@pytest.mark.parametrize("network, expected", [("recovered", 1.69), ("shipped", 1.83)])
def test_isolated_network_oscillates_in_trot(seed, network, expected):
    c = CPGConfig() if network == "recovered" else _shipped_cpg()
    t, yf = simulate(seed, dt=0.0005, c=c)
    on = rising_edges(yf > 0, t)
    on = [o[o > 10.0] for o in on]  # after settling
    assert all(len(o) >= 4 for o in on), "no sustained oscillation"
    period = np.median(np.diff(on[0]))
    assert period == pytest.approx(expected, abs=0.01)
    lf, rf, lh, rh = (o[: min(map(len, on))] for o in on)
    assert np.all(np.abs(wrap((rh - lf) / period)) < 0.05)      # diagonal in phase
    assert np.all(np.abs(wrap((lh - rf) / period)) < 0.05)
    assert np.all(np.abs(np.abs(wrap((rf - lf) / period)) - 0.5) < 0.05)  # fore pair anti-phase


def test_seed_changes_initial_state():
    assert initial_state(0, 0.5) != initial_state(1, 0.5)
    assert initial_state(3, 0.5) == initial_state(3, 0.5)


def cpg_step_by_leg(state, w, s, tr, feed_e, feed_f, dt):
    """The module's equations as a plain loop over the legs and their CONTRA / IPSI partners:
    the readable reference for the written-out ``cpg_step``."""
    from gaitsim.cpg import CONTRA, IPSI, CPGState
    ue, uf, ve, vf = state
    ye, yf = state.ye, state.yf
    kr, ka = dt / tr, dt / w.ta
    nue, nuf, nve, nvf = [], [], [], []
    for i in range(4):
        j, k = CONTRA[i], IPSI[i]
        nue.append(ue[i] + kr * (-ue[i] + w.c * yf[i] + w.a * ye[j] + w.b * ye[k] - w.beta * ve[i] + s + feed_e[i]))
        nuf.append(uf[i] + kr * (-uf[i] + w.c * ye[i] + w.a * yf[j] + w.b * yf[k] - w.beta * vf[i] + s + feed_f[i]))
        nve.append(ve[i] + ka * (ye[i] - ve[i]))
        nvf.append(vf[i] + ka * (yf[i] - vf[i]))
    return CPGState(tuple(nue), tuple(nuf), tuple(nve), tuple(nvf))


def test_written_out_step_is_the_loop_over_the_legs_bit_for_bit():
    """Random states, weights (each of a, b, c distinct, so a partner mixed up would show) and feedback."""
    from gaitsim.cpg import CPGState
    rng = np.random.default_rng(7)
    for _ in range(2000):
        st = CPGState(*(tuple(rng.uniform(-1, 1, 4).tolist()) for _ in range(4)))
        w = CPGWeights(*rng.uniform(0.1, 1.0, 2).tolist(), *rng.uniform(-2.0, 0.0, 3).tolist())
        fe, ff = rng.uniform(-1, 1, 4).tolist(), rng.uniform(-1, 1, 4).tolist()
        s, tr, dt = rng.uniform(0.5, 2.0), rng.uniform(0.02, 0.1), rng.choice([0.0005, 0.001])
        assert cpg_step(st, w, s, tr, fe, ff, dt) == cpg_step_by_leg(st, w, s, tr, fe, ff, dt)
