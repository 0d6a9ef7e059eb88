"""Faults during a run, output safety, classify on bad files, determinism (issue 5)."""
from __future__ import annotations

import csv
import errno
import io
import json
import math
import os
import signal
import subprocess
import sys
import time

import h5py
import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from gaitsim import run_episode
from gaitsim.body import Body
from gaitsim.config import load_config
from gaitsim.controller import initial_controller_state
from gaitsim.record import EpisodeWriteError, read_episode, write_episode
from gaitsim_cli.main import app
from tests.conftest import ROOT, ctrl_c_default

SMOKE = ROOT / "configs" / "smoke.yaml"
SHORT = ["duration=0.5"]
CLI = [sys.executable, "-m", "gaitsim_cli.main"]


def invoke(*args):
    result = CliRunner().invoke(app, [str(a) for a in args], catch_exceptions=False)
    err = [ln for ln in result.stderr.splitlines() if not ln.startswith("running ")]
    return result.exit_code, result.stdout, err


def attrs_of(path):
    with h5py.File(path) as f:
        return {k: (v.decode() if isinstance(v, bytes) else v) for k, v in f.attrs.items()}


def datasets_of(path):
    out = {}
    with h5py.File(path) as f:
        f.visititems(lambda n, o: out.__setitem__(n, o[()]) if isinstance(o, h5py.Dataset) else None)
    return out


def leftovers(folder):
    return sorted(p.name for p in folder.iterdir() if p.name.startswith("."))


@pytest.fixture(scope="module")
def episode_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("ep") / "good.h5"
    run_episode(load_config(SMOKE, SHORT)).save(path)
    return path


# -- the robot falls, the physics diverges ------------------------------------------------------

def test_fall_writes_file_with_status_and_time_and_exits_0(tmp_path):
    out = tmp_path / "f.h5"
    code, stdout, err = invoke("run", SMOKE, *[a for s in SHORT for a in ("--set", s)],
                               "--set", "termination.min_height=10", "--out", out)
    assert code == 0, err
    first = stdout.splitlines()[0]
    assert first.startswith("status        fell at t=0.00 s: torso height ") and "< termination.min_height 10 m" in first
    a = attrs_of(out)
    assert a["status"] == "fell" and a["end_time"] == 0.0 and "termination.min_height" in a["reason"]


def _sense_after(n_calls, change):
    """A Body.sense that reports the real state for n_calls steps, then ``change(sensors)``."""
    real = Body.sense
    calls = {"n": 0}

    def sense(self):
        sen = real(self)
        calls["n"] += 1
        return change(sen) if calls["n"] > n_calls else sen
    return sense


def test_fall_mid_run_stops_at_once_at_that_time(monkeypatch):
    monkeypatch.setattr(Body, "sense", _sense_after(300, lambda s: s._replace(pitch=1.5)))
    cfg = load_config(SMOKE, SHORT)
    r = run_episode(cfg)
    assert r.status == "fell" and r.steps == 300
    assert r.end_time == pytest.approx(300 * cfg.physics.timestep)
    assert "|pitch| 1.5 rad > termination.max_pitch" in r.reason
    assert r.traces["time"][-1] < r.end_time


def test_nan_state_is_diverged_at_that_time(monkeypatch, tmp_path):
    monkeypatch.setattr(Body, "sense", _sense_after(250, lambda s: s._replace(load=(math.nan, 0.0, 0.0, 0.0))))
    cfg = load_config(SMOKE, SHORT)
    r = run_episode(cfg)
    assert r.status == "diverged" and r.reason == "non-finite contact force (load)"
    assert r.end_time == pytest.approx(250 * cfg.physics.timestep)
    for k, v in r.traces.items():  # what was recorded before is finite
        if v.dtype.kind == "f":
            assert np.isfinite(v).all(), k
    a = attrs_of(r.save(tmp_path / "d.h5"))
    assert a["status"] == "diverged" and a["end_time"] == pytest.approx(250 * cfg.physics.timestep)


def test_real_divergence_writes_file_and_exits_1(tmp_path):
    out = tmp_path / "d.h5"  # an absurd initial speed: PyBullet's state turns infinite
    code, stdout, err = invoke("run", SMOKE, "--set", "duration=0.5", "--set", "initial.vx=1e300", "--out", out)
    assert code == 1, err
    assert stdout.splitlines()[0].startswith("status        diverged at t=0.00 s: non-finite state (")
    assert "file written, exit code 1" in stdout.splitlines()[0]
    assert attrs_of(out)["status"] == "diverged"


# -- Ctrl-C -------------------------------------------------------------------------------------

def test_ctrl_c_stops_the_run_and_leaves_no_file(tmp_path):
    out = tmp_path / "i.h5"
    p = subprocess.Popen(CLI + ["run", str(SMOKE), "--set", "duration=300", "--out", str(out)],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         preexec_fn=ctrl_c_default)   # foreground, as typed
    try:
        assert p.stderr.readline().startswith("running smoke: 300 s simulated")
        time.sleep(0.3)
        sent = time.monotonic()
        p.send_signal(signal.SIGINT)
        stdout, stderr = p.communicate(timeout=60)
    finally:
        p.kill()
    assert time.monotonic() - sent < 10, "the episode stops soon after Ctrl-C"
    assert p.returncode == 130, stderr
    assert stderr.strip().startswith("error: interrupted at t=") and stderr.strip().endswith(": no file written")
    assert "Traceback" not in stderr
    assert list(tmp_path.iterdir()) == []
    code, _, err = invoke("run", SMOKE, "--set", "duration=0.3", "--out", out)  # the next run works
    assert code == 0, err and out.exists()


def test_stop_callback_ends_the_episode_as_interrupted():
    r = run_episode(load_config(SMOKE, SHORT), stop=lambda: True)
    assert r.status == "interrupted" and r.end_time < 0.5


# -- output -------------------------------------------------------------------------------------

def test_existing_result_is_not_overwritten_without_force(tmp_path, episode_file):
    out = tmp_path / "o.h5"
    out.write_bytes(b"precious")
    code, _, err = invoke("run", SMOKE, "--set", "duration=0.3", "--out", out)
    assert code == 2 and err == [f"error: {out} exists; use --force to overwrite it"]
    assert out.read_bytes() == b"precious"
    code, _, err = invoke("run", SMOKE, "--set", "duration=0.3", "--out", out, "--force")
    assert code == 0, err
    assert attrs_of(out)["status"] == "ok"


def test_out_is_a_folder(tmp_path):
    code, _, err = invoke("run", SMOKE, "--out", tmp_path)
    assert code == 2 and err == [f"error: --out {tmp_path}: is a folder, expected a file name such as "
                                 f"{tmp_path / 'smoke.h5'}"]


def test_out_folder_cannot_be_created(tmp_path):
    (tmp_path / "file.txt").write_text("a regular file")
    out = tmp_path / "file.txt" / "sub" / "x.h5"
    code, _, err = invoke("run", SMOKE, "--out", out)
    assert code == 2
    assert err == [f"error: --out {out}: cannot create folder {out.parent}: {tmp_path / 'file.txt'} is a file"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["file.txt"]


def test_out_folder_not_writable(tmp_path, monkeypatch):
    import tempfile

    def refuse(*a, **k):
        raise PermissionError(errno.EACCES, "Permission denied")
    monkeypatch.setattr(tempfile, "mkstemp", refuse)  # root ignores chmod, so refuse like a read-only folder
    code, _, err = invoke("run", SMOKE, "--out", tmp_path / "x.h5")
    assert code == 2 and err == [f"error: --out {tmp_path / 'x.h5'}: folder {tmp_path} is not writable "
                                 "(Permission denied)"]


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes into read-only folders")
def test_read_only_folder(tmp_path):
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o555)
    code, _, err = invoke("run", SMOKE, "--out", ro / "x.h5")
    assert code == 2 and "is not writable (Permission denied)" in err[0]


def test_full_disk_is_a_clear_error_and_leaves_nothing(tmp_path, monkeypatch):
    import gaitsim.atomic

    def full(fd):
        raise OSError(errno.ENOSPC, "No space left on device")
    monkeypatch.setattr(gaitsim.atomic.os, "fsync", full)
    out = tmp_path / "x.h5"
    code, stdout, err = invoke("run", SMOKE, "--set", "duration=0.3", "--out", out)
    assert code == 1
    assert err == [f"error: cannot write {out}: No space left on device; no file written"]
    assert list(tmp_path.iterdir()) == [], "neither the file nor its temporary is left"


def test_write_episode_never_leaves_a_partial_file(tmp_path, episode_file, monkeypatch):
    traces, attrs = read_episode(episode_file)
    attrs = {k: v for k, v in attrs.items() if k not in ("format", "legs", "conventions")}

    def interrupted(src, dst):
        raise KeyboardInterrupt
    monkeypatch.setattr(os, "replace", interrupted)
    with pytest.raises(KeyboardInterrupt):
        write_episode(tmp_path / "x.h5", traces, attrs)
    assert list(tmp_path.iterdir()) == []
    monkeypatch.undo()
    with pytest.raises(EpisodeWriteError, match="it is a folder"):
        write_episode(tmp_path, traces, attrs)


# -- classify on bad files ----------------------------------------------------------------------

def test_classify_skips_bad_files_names_them_and_counts(tmp_path, episode_file):
    good1, good2 = tmp_path / "a_good.h5", tmp_path / "z_good.h5"
    good1.write_bytes(episode_file.read_bytes())
    good2.write_bytes(episode_file.read_bytes())
    corrupt = tmp_path / "corrupt.h5"
    corrupt.write_bytes(np.random.default_rng(0).bytes(20000))
    truncated = tmp_path / "truncated.h5"
    truncated.write_bytes(episode_file.read_bytes()[: episode_file.stat().st_size // 2])
    foreign = tmp_path / "foreign.h5"
    with h5py.File(foreign, "w") as f:
        f["x"] = [1.0, 2.0]
    shaped = tmp_path / "shape.h5"
    shaped.write_bytes(episode_file.read_bytes())
    with h5py.File(shaped, "a") as f:
        del f["legs/load"]
        f["legs/load"] = [1.0, 2.0]
    files = [good1, corrupt, truncated, foreign, shaped, good2]
    code, stdout, err = invoke("classify", *files, "--format", "csv")
    assert code == 1
    assert stdout.count("good.h5") == 2 and str(good1) in stdout and str(good2) in stdout
    warned = "\n".join(err)
    assert f"warning: skipped {corrupt}: cannot read as HDF5" in warned
    assert f"warning: skipped {truncated}: cannot read as HDF5" in warned and "truncated file" in warned
    assert f"warning: skipped {foreign}: not a gaitsim episode file" in warned
    assert f"warning: skipped {shaped}: datasets ['legs/load'] do not have the documented shape" in warned
    assert err[-1] == "warning: 4 of 6 files skipped"
    assert "Traceback" not in warned


def test_classify_warns_about_files_whose_loads_were_sampled(tmp_path, episode_file):
    """A file from before the loads were recorded as interval means (no physics.load_record) is classified,
    with one warning that its load differences may be aliased; a current file gets none."""
    old = tmp_path / "old.h5"
    old.write_bytes(episode_file.read_bytes())
    with h5py.File(old, "a") as f:
        physics = json.loads(f.attrs["physics"])
        del physics["load_record"]
        f.attrs["physics"] = json.dumps(physics)
    code, stdout, err = invoke("classify", episode_file, old, "--format", "csv")
    assert code == 0
    rows = list(csv.DictReader(io.StringIO(stdout)))
    assert [r["load_record"] for r in rows] == ["interval mean", "sampled"]
    assert sum("1 of 2 episodes were recorded before the loads were averaged" in e for e in err) == 1
    code, _, err = invoke("classify", episode_file)
    assert code == 0 and not any("recorded before the loads" in e for e in err)


def test_damaged_files_are_episode_file_errors(tmp_path, episode_file):
    """Bytes overwritten anywhere: read_episode raises EpisodeFileError (or reads), never anything else."""
    from gaitsim.record import EpisodeFileError
    data = episode_file.read_bytes()
    rng = np.random.default_rng(1)
    for i in range(60):
        b = bytearray(data)
        at = int(rng.integers(0, len(b) - 64))
        b[at:at + 64] = rng.bytes(64)
        p = tmp_path / f"{i}.h5"
        p.write_bytes(bytes(b))
        try:
            read_episode(p)
        except EpisodeFileError:
            pass


# -- determinism --------------------------------------------------------------------------------

def test_same_config_and_seed_give_byte_identical_datasets(tmp_path):
    for name in ("a", "b"):
        code, _, err = invoke("run", SMOKE, "--set", "duration=1", "--out", tmp_path / f"{name}.h5")
        assert code == 0, err
    a, b = datasets_of(tmp_path / "a.h5"), datasets_of(tmp_path / "b.h5")
    assert sorted(a) == sorted(b)
    for k in a:
        assert a[k].dtype == b[k].dtype and a[k].tobytes() == b[k].tobytes(), k
    aa, ab = attrs_of(tmp_path / "a.h5"), attrs_of(tmp_path / "b.h5")
    assert [k for k in aa if str(aa[k]) != str(ab[k])] == ["wall_time"]


def test_a_different_seed_changes_only_the_initial_cpg_state(tmp_path):
    cfg0, cfg7 = load_config(SMOKE, ["duration=1"]), load_config(SMOKE, ["duration=1", "seed=7"])
    s0, s7 = initial_controller_state(cfg0), initial_controller_state(cfg7)
    assert s0.cpg != s7.cpg and s0.load_filtered == s7.load_filtered
    p0, p7 = run_episode(cfg0).save(tmp_path / "s0.h5"), run_episode(cfg7).save(tmp_path / "s7.h5")
    a0, a7 = attrs_of(p0), attrs_of(p7)
    assert sorted(k for k in a0 if str(a0[k]) != str(a7[k])) == ["config", "seed", "wall_time"]
    c0, c7 = yaml.safe_load(a0["config"]), yaml.safe_load(a7["config"])
    assert {k for k in c0 if c0[k] != c7[k]} == {"seed"}  # URDF, physics, controller all equal
    assert a0["physics"] == a7["physics"] and a0["versions"] == a7["versions"]
    d0, d7 = datasets_of(p0), datasets_of(p7)
    differ_at_t0 = {k for k in d0 if not np.array_equal(d0[k][0], d7[k][0])}
    assert differ_at_t0 <= {"cpg/flexor", "cpg/extensor", "legs/swing", "legs/hip_torque", "legs/knee_force"}
    assert {"cpg/flexor", "cpg/extensor"} & differ_at_t0
    for k in ("time", "body/x", "body/z", "body/pitch", "body/vx", "legs/hip_angle", "legs/length", "legs/load"):
        assert np.array_equal(d0[k][0], d7[k][0]), k  # the body starts the same


def test_classify_refuses_bad_options_before_reading_anything(tmp_path, episode_file):
    """A bad --warmup or --table is a one-line error with exit 2, never a traceback, and no file."""
    (tmp_path / "d").mkdir()
    (tmp_path / "f.txt").write_text("x")
    cases = [
        (["--warmup", "-1"], "error: --warmup -1: expected a time >= 0 s"),
        (["--timeline", "--warmup", "1"], "error: --warmup does not apply to --timeline"),
        (["--timeline", "--table", tmp_path / "t.md"], "error: --table writes the 3x3 table of whole episodes"),
        (["--table", tmp_path / "d"], f"error: --table {tmp_path / 'd'}: is a folder"),
        (["--table", tmp_path / "f.txt" / "x.md"], f"cannot create folder {tmp_path / 'f.txt'}: "
                                                   f"{tmp_path / 'f.txt'} is a file"),
    ]
    for args, message in cases:
        code, stdout, err = invoke("classify", episode_file, *args)
        assert code == 2 and len(err) == 1 and err[0].startswith("error: --") and message in err[0], (args, err)
        assert stdout == ""
    assert sorted(p.name for p in tmp_path.iterdir()) == ["d", "f.txt"]


def test_classify_table_in_a_new_folder_and_a_warmup_past_the_end(tmp_path, episode_file):
    out = tmp_path / "new" / "deeper" / "t.md"
    code, stdout, err = invoke("classify", episode_file, "--table", out)
    assert code == 0, err
    assert "rule" in out.read_text() and f"wrote {out}" in stdout
    assert "## The rule as a gradient (no thresholds)" in out.read_text()
    code, stdout, err = invoke("classify", episode_file, "--warmup", "100")
    assert code == 0 and " none " in stdout
    assert any("--warmup 100 s is not shorter than the episode" in line for line in err), err


def test_a_fall_before_the_warmup_is_said_and_keeps_the_configured_target(tmp_path):
    out = tmp_path / "f.h5"
    code, stdout, err = invoke("run", SMOKE, *[a for s in SHORT for a in ("--set", s)],
                               "--set", "termination.min_height=10", "--out", out)
    assert code == 0, err
    assert "note          the episode ended before the analysis warm-up" in stdout
    assert "(target " in stdout and "as configured)" in stdout
    code, stdout, err = invoke("classify", out, "--timeline")
    assert code == 0 and any("no whole stride after the start-up" in line for line in err), err
