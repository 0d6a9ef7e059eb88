import signal
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture
def root() -> Path:
    return ROOT


def standing_loads(body, cfg, steps: int = 3000) -> list[float]:
    """The four foot loads after ``steps`` steps standing, held by the stance PD with the CPG off
    (hips by a stiff PD on zero angle); any engine's body (gaitsim.body.Body's interface)."""
    st = cfg.pd.stance
    body.reset(body.standing_height(st.length_target), 0.0, 0.0, 0.0, st.length_target)
    for _ in range(steps):
        s = body.sense()
        body.actuate([-20 * h - 1.0 * w for h, w in zip(s.hip, s.hip_rate)],
                     [st.length_kp * (st.length_target - l) - st.length_kd * v
                      for l, v in zip(s.length, s.length_rate)])
        body.step()
    return list(body.sense().load)


def ctrl_c_default() -> None:
    """A child's SIGINT as in a terminal's foreground (``preexec_fn``), whatever this test run inherited: pytest
    started with `&` or nohup passes SIGINT ignored to its children, and Python then installs no KeyboardInterrupt
    handler."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)
