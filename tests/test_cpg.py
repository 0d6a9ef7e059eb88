"""The isolated Matsuoka network: it oscillates, with the expected period, in a trot."""
import numpy as np
import pytest

from gaitsim.analysis.events import rising_edges, wrap
from gaitsim.config import CPGConfig
from gaitsim.cpg import CPGWeights, cpg_step, initial_state


def simulate(seed=0, seconds=20.0, dt=0.001):
    c = CPGConfig()
    w = CPGWeights(c.ta, c.beta, c.a, c.b, c.c)
    st = initial_state(seed, c.init_noise)
    zero = (0.0,) * 4
    yf = []
    for _ in range(int(seconds / dt)):
        st = cpg_step(st, w, c.s, c.tr, zero, zero, dt)
        yf.append(st.yf)
    return np.arange(len(yf)) * dt, np.array(yf)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_isolated_network_oscillates_in_trot(seed):
    t, yf = simulate(seed)
    on = rising_edges(yf > 0, t)
    on = [o[o > 10.0] for o in on]  # after settling
    assert all(len(o) >= 4 for o in on), "no sustained oscillation"
    period = np.median(np.diff(on[0]))
    assert 1.2 < period < 2.2  # about 1.7 s per model-notes.md
    lf, rf, lh, rh = (o[: min(map(len, on))] for o in on)
    assert np.all(np.abs(wrap((rh - lf) / period)) < 0.05)      # diagonal in phase
    assert np.all(np.abs(wrap((lh - rf) / period)) < 0.05)
    assert np.all(np.abs(np.abs(wrap((rf - lf) / period)) - 0.5) < 0.05)  # fore pair anti-phase


def test_seed_changes_initial_state():
    assert initial_state(0, 0.5) != initial_state(1, 0.5)
    assert initial_state(3, 0.5) == initial_state(3, 0.5)
