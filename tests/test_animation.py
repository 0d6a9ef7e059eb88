"""The stick-figure movie (gaitsim.animation): `gaitsim animate` writes a whole movie or, for bad input,
nothing and a clear message (where it puts the feet: tests/test_kinematics.py)."""
from __future__ import annotations

import numpy as np
import pytest
from PIL import Image
from typer.testing import CliRunner

from gaitsim.animation import AnimationError, window
from gaitsim.config import load_config
from gaitsim.episode import run_episode
from gaitsim_cli.main import app
from tests.conftest import ROOT


@pytest.fixture(scope="module")
def trot(tmp_path_factory):
    """A 4 s trot at 1.1 m/s target, saved."""
    res = run_episode(load_config(ROOT / "configs" / "model.yaml", ["duration=4", "speed=1.08"]))
    path = res.save(tmp_path_factory.mktemp("anim") / "trot.h5")
    return res.traces, res.attrs(), path


def test_window_defaults_to_the_last_seconds_and_refuses_outside():
    t = np.linspace(0, 10, 1001)
    assert window(t, None, 2.0) == (8.0, 10.0)
    assert window(t, 9.5, 2.0) == (9.5, 10.0)
    with pytest.raises(AnimationError, match="outside the episode"):
        window(t, 12.0, 2.0)
    with pytest.raises(AnimationError, match="positive"):
        window(t, None, 0.0)


def test_cli_writes_a_whole_gif(trot, tmp_path):
    _, _, path = trot
    out = tmp_path / "movies" / "trot.gif"
    result = CliRunner().invoke(app, ["animate", str(path), "--out", str(out), "--duration", "0.4",
                                      "--fps", "10", "--slowdown", "2"])
    assert result.exit_code == 0, result.output
    with Image.open(out) as im:
        assert im.n_frames == 8                     # 0.4 s x 10 frames/s x 2 slower
    assert sorted(p.name for p in out.parent.iterdir()) == ["trot.gif"]   # no temporary file left


@pytest.mark.parametrize("args, message", [
    (["--start", "99"], "outside the episode"),
    (["--out", "{tmp}/m.avi"], "unknown movie format"),
    (["--duration", "-1"], "positive"),
    (["--fps", "0"], "expected fps >= 1"),
])
def test_cli_bad_request_exits_2_and_writes_nothing(trot, tmp_path, args, message):
    _, _, path = trot
    args = [a.format(tmp=tmp_path) for a in args]
    if "--out" not in args:
        args += ["--out", str(tmp_path / "m.gif")]
    result = CliRunner().invoke(app, ["animate", str(path), *args])
    assert result.exit_code == 2
    assert message in result.stderr
    assert list(tmp_path.iterdir()) == []


def test_cli_refuses_a_file_that_is_not_an_episode(tmp_path):
    bad = tmp_path / "bad.h5"
    bad.write_text("not hdf5")
    result = CliRunner().invoke(app, ["animate", str(bad), "--out", str(tmp_path / "m.gif")])
    assert result.exit_code == 2
    assert "bad.h5" in result.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.h5"]
