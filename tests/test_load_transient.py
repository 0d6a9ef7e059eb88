"""studies/load_transient.py: its wrapped controller step is the shipped one, changed only where it says."""
import sys

import numpy as np

import gaitsim.episode as episode
from gaitsim.config import load_config
from gaitsim.controller import control_step
from tests.conftest import ROOT

sys.path.insert(0, str(ROOT / "studies"))
import load_transient as lt  # noqa: E402

CFG = ROOT / "configs" / "smoke.yaml"


def _run(step, overrides=()):
    episode.control_step = step
    try:
        return episode.run_episode(load_config(CFG, ["duration=0.6", *overrides])).traces
    finally:
        episode.control_step = control_step


def test_the_wrapped_filter_on_every_foot_is_the_shipped_filter():
    """The study's low-pass on all four feet gives the very traces of feedback.load_filter_tau = 5 ms,
    so its fore-only and hind-only variants change what they say and nothing else."""
    wrapped = _run(lt.patched_step(lt.VARIANTS["all 5 ms"]))
    shipped = _run(control_step, [f"feedback.load_filter_tau={lt.TAU}"])
    raw = _run(lt.patched_step(None))
    for key in ("body/pitch", "cpg/flexor", "legs/load_feedback"):
        assert np.array_equal(wrapped[key], shipped[key]), key
    assert not np.array_equal(wrapped["cpg/flexor"], raw["cpg/flexor"])   # the filter acts in 0.6 s


def test_a_delay_shifts_the_fore_feet_load_only():
    d = _run(lt.patched_step(("delay", 0.004)))   # 8 physics steps of 0.5 ms, 2 record samples
    raw = _run(lt.patched_step(None))
    dt = load_config(CFG).physics.timestep
    n = int(round(0.004 / dt))
    fb, load = d["legs/load_feedback"], raw["legs/load_feedback"]
    step = int(round(np.median(np.diff(d["time"])) / dt))   # record rate in physics steps
    assert not np.array_equal(fb[:, :2], load[:, :2])
    assert n % step == 0
    k = n // step
    # up to the first difference in the motion the hind feet agree, and the fore feet are the raw ones k samples late
    first = np.flatnonzero(np.any(d["body/z"][:, None] != raw["body/z"][:, None], axis=1))
    upto = first[0] if len(first) else len(fb)
    assert np.array_equal(fb[k:upto, :2], load[:upto - k, :2])
    assert np.array_equal(fb[:upto, 2:], load[:upto, 2:])
