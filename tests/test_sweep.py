"""The sweep runner: expansion, resolving, resume, failures, signals, dask, classify of a folder."""
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import h5py
import numpy as np
import pandas as pd
import pytest

from gaitsim.config import load_config
from gaitsim.model import bundled_urdf
from gaitsim.record import TRACES, read_episode
from gaitsim.sweep import (SweepError, _remote_job, config_hash, episode_file_status, expand, load_sweep,
                           plan_sweep, read_manifest, run_one, run_sweep, write_manifest)
from tests.conftest import ROOT, ctrl_c_default

SMOKE = ROOT / "configs" / "smoke.yaml"
CLI = [sys.executable, "-m", "gaitsim_cli.main"]


def sweep_file(tmp_path: Path, body: str, name: str = "sw.yaml", duration: float = 0.6) -> Path:
    """A sweep file in tmp_path whose base is configs/smoke.yaml, given as a relative path."""
    base = os.path.relpath(SMOKE, tmp_path)
    path = tmp_path / name
    path.write_text(f"base: {base}\nduration: {duration}\nanalysis: {{warmup: 0.2}}\n{body}")
    return path


def cli(*args, **kw):
    return subprocess.run(CLI + [str(a) for a in args], capture_output=True, text=True, **kw)


def assert_folder_consistent(out: Path, n: int) -> pd.DataFrame:
    assert not list(out.glob("*.tmp")) and not list(out.glob(".*.tmp"))
    df = read_manifest(out)
    assert len(df) == n and df["hash"].is_unique and df["episode"].is_unique
    for _, r in df.iterrows():
        if isinstance(r["file"], str) and r["file"]:
            assert episode_file_status(out / r["file"]) == r["status"]
    return df


# --------------------------------------------------------------------------------------------
# Expansion (pure)

def test_grid_is_a_cartesian_product_in_order():
    eps = expand({"grid": {"speed": [0.5, 1.0, 1.5], "feedback.k2": [0, 0.08], "seed": [0, 1]}})
    assert len(eps) == 12
    assert eps[0] == ("speed=0.5,feedback.k2=0,seed=0", {"speed": 0.5, "feedback.k2": 0, "seed": 0})
    assert eps[-1][0] == "speed=1.5,feedback.k2=0.08,seed=1"
    assert len({n for n, _ in eps}) == 12


def test_zip_varies_together_and_combines_with_grid_and_set():
    eps = expand({"zip": {"speed": [0.5, 1.0], "seed": [3, 4]}, "grid": {"feedback.k2": [0, 0.1]},
                  "set": {"duration": 3, "initial": {"vx": 0.2}}})
    assert [v for _, v in eps] == [
        {"feedback.k2": k2, "speed": s, "seed": seed, "duration": 3, "initial.vx": 0.2}
        for k2 in (0, 0.1) for s, seed in ((0.5, 3), (1.0, 4))]


def test_list_of_blocks_is_a_union_and_values_may_be_mappings():
    ramp = {"start": 0.25, "end": 2.6, "accel": 0.14}
    eps = expand([{"grid": {"speed": [0.5, 1.0]}}, {"grid": {"speed": [ramp]}, "set": {"duration": 40}}])
    assert [n for n, _ in eps] == ["speed=0.5", "speed=1.0", "speed={start:0.25,end:2.6,accel:0.14},duration=40"]
    assert eps[2][1]["speed"] == ramp


@pytest.mark.parametrize("section, words", [
    ({"grid": {}}, ["sweep.grid", "empty"]),
    ({"grid": {"speed": []}}, ["sweep.grid.speed", "empty"]),
    ({"zip": {"speed": [1, 2], "seed": [1]}}, ["sweep.zip", "equal lengths", "speed: 2", "seed: 1"]),
    ({"grid": {"speed": 1.0}}, ["sweep.grid.speed", "list"]),
    ({"gird": {"speed": [1]}}, ["sweep.gird", "did you mean 'grid'"]),
    ([], ["sweep", "empty"]),
    ([{"grid": {"speed": [1]}}, {}], ["sweep[1]", "empty"]),
    ({"grid": {"sped": [1]}}, ["sped", "did you mean 'speed'"]),
    ({"grid": {"seed": [1]}, "zip": {"seed": [2]}}, ["seed", "both"]),
])
def test_bad_sweep_sections_name_the_key(section, words):
    with pytest.raises(SweepError) as e:
        expand(section, "s.yaml")
    for w in words:
        assert w in str(e.value), str(e.value)


@pytest.mark.parametrize("body, key, line", [
    ("sweep:\n  grid: {}\n", "sweep.grid", 5),
    ("sweep:\n  zip:\n    speed: [0.5, 1.0]\n    seed: [0, 1, 2]\n", "sweep.zip", 5),
])
def test_cli_bad_sweep_exits_2_naming_file_and_key(tmp_path, body, key, line):
    path = sweep_file(tmp_path, body)
    r = cli("sweep", path, "--out", tmp_path / "out")
    assert r.returncode == 2, r.stderr
    assert f"sw.yaml:{line}" in r.stderr and key in r.stderr
    assert not (tmp_path / "out").exists()


def test_bad_value_in_a_sweep_names_the_file_line_and_episode(tmp_path):
    path = sweep_file(tmp_path, "sweep:\n  grid: {speed: [1.0, -1]}\n")
    with pytest.raises(SweepError) as e:
        load_sweep(path)
    assert "sw.yaml:5" in str(e.value) and "'speed'" in str(e.value) and "episode speed=-1" in str(e.value)


# --------------------------------------------------------------------------------------------
# Resolving

def test_episodes_resolve_as_gaitsim_run_would(tmp_path):
    path = sweep_file(tmp_path, "feedback: {k2: 0.05}\nsweep:\n  grid: {speed: [0.8], seed: [2]}\n"
                                "  set: {physics.solver_iterations: 40}\n")
    sw = load_sweep(path, ["initial.vx=0.1"])
    (ep,) = sw.episodes
    ref = load_config(SMOKE, ["duration=0.6", "analysis.warmup=0.2", "feedback.k2=0.05", "speed=0.8", "seed=2",
                              "physics.solver_iterations=40", "initial.vx=0.1"])
    assert ep.config == ref and ep.hash == config_hash(ref) and ep.file == f"{ep.hash}.h5"
    assert ep.config.feedback.k1 == load_config(SMOKE).feedback.k1   # a mapping merges, not replaces
    assert sw.swept_keys == ["speed", "seed", "physics.solver_iterations"]


def test_a_base_files_paths_resolve_against_that_file(tmp_path):
    """A relative model.urdf in a base file two folders away names the file beside that base."""
    (tmp_path / "models").mkdir()
    (tmp_path / "models" / "q.urdf").write_text(bundled_urdf().read_text())
    (tmp_path / "models" / "base.yaml").write_text(f"base: {os.path.relpath(SMOKE, tmp_path / 'models')}\n"
                                                   "model: {urdf: q.urdf}\n")
    (tmp_path / "runs").mkdir()
    path = tmp_path / "runs" / "sw.yaml"
    path.write_text("base: ../models/base.yaml\nduration: 0.6\nsweep:\n  grid: {seed: [0]}\n")
    (ep,) = load_sweep(path).episodes
    assert ep.config.model.urdf == str((tmp_path / "models" / "q.urdf").resolve())


def test_same_config_twice_runs_once(tmp_path):
    path = sweep_file(tmp_path, "sweep:\n  - grid: {seed: [0, 1]}\n  - grid: {seed: [1]}\n")
    sw = load_sweep(path)
    assert len(sw.episodes) == 2 and "same config" in sw.warnings[0]


def test_dry_run_lists_and_writes_nothing(tmp_path):
    path = sweep_file(tmp_path, "sweep:\n  grid: {speed: [0.5, 1.0], seed: [0, 1]}\n")
    r = cli("sweep", path, "--dry-run", "--out", tmp_path / "out")
    assert r.returncode == 0, r.stderr
    assert "speed=1.0,seed=1" in r.stdout and "4 episodes, 4 to run" in r.stdout
    assert not (tmp_path / "out").exists()


# --------------------------------------------------------------------------------------------
# Running

def test_run_skip_finished_rerun_missing_and_force(tmp_path):
    path = sweep_file(tmp_path, "sweep:\n  grid: {speed: [0.6, 1.1], seed: [0, 1]}\n")
    out = tmp_path / "out"
    df = run_sweep(path, out=out, workers=2, progress=False)
    assert df.attrs["sweep"]["ran"] == 4 and (df.status == "ok").all()
    assert list(df.columns[:7]) == ["episode", "hash", "file", "status", "reason", "speed", "seed"]
    assert {"speed_target", "measured_speed", "gait", "wall_time", "write_time"} <= set(df.columns)
    assert sorted(p.name for p in out.glob("*.h5")) == sorted(df.file)
    mtimes = {p.name: p.stat().st_mtime_ns for p in out.glob("*.h5")}

    again = run_sweep(path, out=out, workers=2, progress=False)
    assert again.attrs["sweep"]["ran"] == 0 and again.attrs["sweep"]["skipped"] == 4
    assert {p.name: p.stat().st_mtime_ns for p in out.glob("*.h5")} == mtimes
    pd.testing.assert_frame_equal(again, df)

    (out / df.file[1]).unlink()
    third = run_sweep(path, out=out, workers=2, progress=False)
    assert third.attrs["sweep"]["ran"] == 1 and (out / df.file[1]).exists()

    forced = run_sweep(path, out=out, workers=2, force=True, progress=False)
    assert forced.attrs["sweep"]["ran"] == 4
    assert_folder_consistent(out, 4)


def test_a_file_made_by_other_code_is_run_again(tmp_path):
    """Resuming must not mix in traces of other code: a finished file whose source digest differs
    (or is missing, as in files written before it was recorded) is stale and runs again."""
    import h5py
    path = sweep_file(tmp_path, "sweep:\n  grid: {seed: [0, 1]}\n")
    out = tmp_path / "out"
    df = run_sweep(path, out=out, workers=1, progress=False)
    with h5py.File(out / df.file[0], "r+") as f:
        v = json.loads(f.attrs["versions"])
        f.attrs["versions"] = json.dumps({**v, "source_sha256": "0" * 64})
    _, _, plan = plan_sweep(load_sweep(path), out)
    assert [i.state for i in plan] == ["todo", "done"] and "other code" in plan[0].file_status
    notes = []
    again = run_sweep(path, out=out, workers=1, progress=False, log=notes.append)
    assert again.attrs["sweep"]["ran"] == 1 and again.attrs["sweep"]["skipped"] == 1
    assert any("1 finished episode file(s) were made by other gaitsim code" in n for n in notes)
    with h5py.File(out / df.file[0]) as f:
        assert json.loads(f.attrs["versions"])["source_sha256"] != "0" * 64
    assert_folder_consistent(out, 2)


@pytest.mark.skipif(sys.version_info < (3, 11), reason="PYTHONSAFEPATH is Python 3.11+")
def test_workers_import_gaitsim_from_where_we_did_not_from_the_working_directory(tmp_path, monkeypatch):
    """The forkserver starts as `python -c` in our working directory; a gaitsim package there (a checkout,
    with the installed copy running the sweep) must not be what the workers run."""
    import gaitsim
    from gaitsim.sweep import _workers_import_like_us
    (tmp_path / "gaitsim").mkdir()
    (tmp_path / "gaitsim" / "__init__.py").write_text("")
    monkeypatch.chdir(tmp_path)
    probe = [sys.executable, "-c", "import gaitsim; print(gaitsim.__file__)"]
    before = dict(os.environ)
    with _workers_import_like_us():
        seen = subprocess.run(probe, capture_output=True, text=True, check=True).stdout.strip()
    assert Path(seen).resolve() == Path(gaitsim.__file__).resolve()
    assert dict(os.environ) == before   # restored


def test_failed_episodes_are_recorded_and_the_sweep_goes_on(tmp_path, monkeypatch):
    bad = tmp_path / "bad.urdf"
    bad.write_text("<robot name='x'><link name=")
    path = sweep_file(tmp_path, "sweep:\n"
                                "  - grid: {seed: [0]}\n"
                                "  - set: {termination.min_height: 10.0}\n"
                                "  - set: {model.urdf: bad.urdf}\n")
    out = tmp_path / "out"
    df = run_sweep(path, out=out, workers=2, progress=False).set_index("episode")
    assert df.loc["seed=0", "status"] == "ok"
    assert df.loc["termination.min_height=10.0", "status"] == "fell"   # a result, with its file
    assert episode_file_status(out / df.loc["termination.min_height=10.0", "file"]) == "fell"
    err = df.loc["model.urdf=bad.urdf"]
    assert err.status == "error" and "urdf" in err.reason.lower() and not isinstance(err.file, str)
    assert df.attrs["sweep"]["failed"] == 1
    # a rerun retries only the failed one
    assert run_sweep(path, out=out, workers=1, progress=False).attrs["sweep"]["ran"] == 1

    # an exception inside the episode loop (serial executor, so the monkeypatch applies)
    import gaitsim.episode

    def boom(cfg, stop=None):
        if cfg.seed == 1:
            raise RuntimeError("solver exploded")
        return real(cfg, stop)
    real = gaitsim.episode.run_episode
    monkeypatch.setattr(gaitsim.episode, "run_episode", boom)
    path2 = sweep_file(tmp_path, "sweep:\n  grid: {seed: [1, 2]}\n", name="sw2.yaml")
    df2 = run_sweep(path2, out=tmp_path / "out2", executor="serial", progress=False).set_index("episode")
    assert df2.loc["seed=1", "status"] == "error" and "solver exploded" in df2.loc["seed=1", "reason"]
    assert df2.loc["seed=2", "status"] == "ok"


def test_diverged_episode_is_failed_and_rerun(tmp_path, monkeypatch):
    import gaitsim.episode
    real = gaitsim.episode.run_episode

    def nan_run(cfg, stop=None):
        r = real(cfg, stop)
        r.status, r.reason = "diverged", "non-finite state or contact force"
        return r
    monkeypatch.setattr(gaitsim.episode, "run_episode", nan_run)
    path = sweep_file(tmp_path, "sweep:\n  grid: {seed: [0]}\n")
    df = run_sweep(path, out=tmp_path / "out", executor="serial", progress=False)
    assert df.status[0] == "diverged" and df.attrs["sweep"]["failed"] == 1
    assert episode_file_status(tmp_path / "out" / df.file[0]) == "diverged"
    monkeypatch.setattr(gaitsim.episode, "run_episode", real)
    df = run_sweep(path, out=tmp_path / "out", executor="serial", progress=False)
    assert df.attrs["sweep"]["ran"] == 1 and df.status[0] == "ok"


def test_sweep_and_gaitsim_run_give_byte_identical_datasets(tmp_path):
    path = sweep_file(tmp_path, "sweep:\n  grid: {seed: [0, 1, 2]}\n", duration=1.0)
    df = run_sweep(path, out=tmp_path / "out", workers=2, progress=False).set_index("episode")
    single = tmp_path / "single.h5"
    r = cli("run", SMOKE, "--set", "duration=1.0", "--set", "analysis.warmup=0.2", "--set", "seed=1",
            "--out", single)
    assert r.returncode == 0, r.stderr
    with h5py.File(single) as a, h5py.File(tmp_path / "out" / df.loc["seed=1", "file"]) as b:
        assert a.attrs["config"] == b.attrs["config"]
        for name in TRACES:
            assert a[name].dtype == b[name].dtype
            assert a[name][()].tobytes() == b[name][()].tobytes(), name


def _start(path: Path, out: Path, *extra, background: bool = False) -> subprocess.Popen:
    """The sweep CLI as a child process; ``background``: started as a shell starts ``cmd &`` (SIGINT ignored),
    otherwise as in a terminal's foreground (SIGINT at its default)."""
    ctrl_c = (lambda: signal.signal(signal.SIGINT, signal.SIG_IGN)) if background else ctrl_c_default
    return subprocess.Popen(CLI + ["sweep", str(path), "--out", str(out), "--workers", "2", "-q", *extra],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, preexec_fn=ctrl_c)


def _wait_for_file(out: Path, proc: subprocess.Popen, timeout: float = 60) -> None:
    t0 = time.monotonic()
    while not list(out.glob("*.h5")):
        assert proc.poll() is None, proc.communicate()
        assert time.monotonic() - t0 < timeout
        time.sleep(0.02)


def _descendants(pid: int) -> list[int]:
    """Every process below ``pid`` (Linux /proc; empty elsewhere)."""
    parents = {}
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
            parents[int(stat.parent.name)] = int(fields[1])
        except (OSError, ValueError, IndexError):
            continue
    found, frontier = [], [pid]
    while frontier:
        p = frontier.pop()
        kids = [c for c, pp in parents.items() if pp == p]
        found += kids
        frontier += kids
    return found


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except (OSError, IndexError):
        return False
    return state not in ("Z", "X")


def test_sigkill_mid_run_then_resume(tmp_path):
    path = sweep_file(tmp_path, "sweep:\n  grid: {seed: [0, 1, 2, 3, 4, 5, 6, 7]}\n", duration=3.0)
    out = tmp_path / "out"
    proc = _start(path, out)
    _wait_for_file(out, proc)
    family = _descendants(proc.pid)
    proc.kill()
    proc.wait()
    deadline = time.monotonic() + 5
    while any(_alive(p) for p in family) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert not [p for p in family if _alive(p)], "worker processes outlived the killed sweep"
    done_before = len(list(out.glob("*.h5")))
    assert done_before < 8
    r = cli("sweep", path, "--out", out, "--workers", "2", "-q")
    assert r.returncode == 0, r.stderr
    assert f"ran {8 - done_before}, skipped {done_before}" in r.stdout
    df = assert_folder_consistent(out, 8)
    assert (df.status == "ok").all()
    assert sorted(p.name for p in out.glob("*.h5")) == sorted(df.file)
    for f in out.glob("*.h5"):
        read_episode(f)  # every file complete and valid


@pytest.mark.parametrize("sig, background", [(signal.SIGINT, False), (signal.SIGTERM, False), (signal.SIGTERM, True)],
                         ids=["ctrl_c", "sigterm", "sigterm_background"])
def test_ctrl_c_stops_keeps_manifest_consistent_and_resumes(tmp_path, sig, background):
    # background: a sweep started with `&` or nohup runs with SIGINT ignored; `kill` (SIGTERM) must still stop it
    # (it ran on to the end when SIGTERM was forwarded as a SIGINT)
    path = sweep_file(tmp_path, "sweep:\n  grid: {seed: [0, 1, 2, 3, 4, 5, 6, 7]}\n", duration=4.0)
    out = tmp_path / "out"
    proc = _start(path, out, background=background)
    _wait_for_file(out, proc)
    files_at_signal = len(list(out.glob("*.h5")))
    proc.send_signal(sig)
    out_text, err = proc.communicate(timeout=30)
    assert proc.returncode == 1 and "interrupted" in err and "resume" in err, (
        proc.returncode, files_at_signal, out_text[-500:], err[-2000:])   # what the sweep did instead
    df = assert_folder_consistent(out, 8)
    files = {p.name for p in out.glob("*.h5")}
    assert files == {f for f in df.file if isinstance(f, str)}   # the manifest lists exactly the files
    assert set(df.status) <= {"ok", "pending", "interrupted"} and (df.status != "ok").any()
    again = run_sweep(path, out=out, workers=2, progress=False)
    assert again.attrs["sweep"]["ran"] == 8 - len(files) and (again.status == "ok").all()


_CTRL_C_IN_FINALIZER = """
import signal, sys
import gaitsim.sweep as sw
real_row, fired = sw._row, []

class CtrlCInFinalizer:
    def __del__(self):
        signal.raise_signal(signal.SIGINT)

def row(ep, swept, status, *a):   # the first finished episode: Ctrl-C while a finalizer runs
    if status == "ok" and not fired:
        fired.append(1)
        CtrlCInFinalizer()
    return real_row(ep, swept, status, *a)

sw._row = row
try:
    sw.run_sweep(sys.argv[1], out=sys.argv[2], workers=2, progress=False, executor=sys.argv[3])
except KeyboardInterrupt:
    sys.exit(1)
"""


@pytest.mark.parametrize("executor", ["process", "serial"])
def test_ctrl_c_lost_in_a_finalizer_still_stops_the_sweep(tmp_path, executor):
    # CPython drops a KeyboardInterrupt raised while a finalizer runs; with only the default
    # handler this sweep ran all 8 episodes and exited 0 (a rare failure of the test above)
    path = sweep_file(tmp_path, "sweep:\n  grid: {seed: [0, 1, 2, 3, 4, 5, 6, 7]}\n", duration=4.0)
    script = tmp_path / "ctrl_c.py"
    script.write_text(_CTRL_C_IN_FINALIZER)
    out = tmp_path / "out"
    r = subprocess.run([sys.executable, str(script), str(path), str(out), executor], capture_output=True, text=True,
                       timeout=120, preexec_fn=ctrl_c_default)
    assert "Exception ignored in" in r.stderr, r.stderr   # the interrupt was swallowed, as meant
    assert r.returncode == 1, r.stderr
    df = assert_folder_consistent(out, 8)
    assert (df.status != "ok").any() and set(df.status) <= {"ok", "interrupted", "pending"}


def test_manifest_write_is_atomic(tmp_path, monkeypatch):
    df = pd.DataFrame({"episode": ["a"], "hash": ["0" * 12], "file": ["x.h5"], "status": ["ok"]})
    write_manifest(df, tmp_path)
    before = (tmp_path / "manifest.csv").read_text()

    def broken(self, *a, **k):
        raise OSError("disk full")
    monkeypatch.setattr(pd.DataFrame, "to_csv", broken)
    with pytest.raises(OSError):
        write_manifest(df.assign(status="error"), tmp_path)
    assert (tmp_path / "manifest.csv").read_text() == before
    assert not list(tmp_path.glob(".*.tmp"))


def test_episode_write_is_atomic(tmp_path, monkeypatch):
    cfg = load_config(SMOKE, ["duration=0.2"])
    import gaitsim.atomic

    def broken(*a, **k):
        raise OSError(28, "No space left on device")
    monkeypatch.setattr(gaitsim.atomic.os, "replace", broken)
    outcome = run_one(cfg, tmp_path / "e.h5")
    assert outcome["status"] == "error" and "No space left" in outcome["reason"]
    assert not list(tmp_path.iterdir())


def test_stale_temporaries_are_removed_and_failed_file_is_rerun(tmp_path):
    path = sweep_file(tmp_path, "sweep:\n  grid: {seed: [0]}\n")
    out = tmp_path / "out"
    out.mkdir()
    sw = load_sweep(path)
    (out / f".{sw.episodes[0].file}.abc123.tmp").write_bytes(b"half a file")
    (out / sw.episodes[0].file).write_bytes(b"not hdf5")   # (cannot happen with atomic writes)
    _, _, plan = plan_sweep(sw, out)
    assert plan[0].state == "todo"
    df = run_sweep(sw, out=out, workers=1, progress=False)
    assert df.status[0] == "ok" and not list(out.glob(".*.tmp"))


def test_report_hook(tmp_path, monkeypatch):
    import types
    calls = []
    mod = types.ModuleType("gaitsim.report")
    mod.build_report = lambda name, out, workers: calls.append((name, Path(out), workers)) or Path(out) / "report.md"
    monkeypatch.setitem(sys.modules, "gaitsim.report", mod)
    path = sweep_file(tmp_path, "report: paper\nsweep:\n  grid: {seed: [0]}\n")
    run_sweep(path, out=tmp_path / "out", executor="serial", progress=False)
    assert calls == [("paper", tmp_path / "out", 1)]   # a serial sweep reads its files in one process

    monkeypatch.setitem(sys.modules, "gaitsim.report", None)   # not written yet: a warning
    said = []
    run_sweep(path, out=tmp_path / "out", executor="serial", progress=False, log=said.append)
    assert any("report 'paper' not built" in s for s in said)


def test_classify_a_sweep_folder(tmp_path):
    path = sweep_file(tmp_path, "sweep:\n  - grid: {speed: [0.8, 1.1]}\n  - set: {termination.min_height: 10.0}\n",
                      duration=1.0)
    out = tmp_path / "out"
    run_sweep(path, out=out, workers=2, progress=False)
    r = cli("classify", out)
    assert r.returncode == 0, r.stderr
    assert "speed=0.8" in r.stdout and "termination.min_height=10.0" in r.stdout
    table = pd.read_csv(out / "episodes.csv")
    assert list(table.columns[:5]) == ["episode", "hash", "speed", "termination.min_height", "status"]
    assert len(table) == 3 and "measured_speed" in table.columns
    assert (out / "episodes_tilt_table.md").read_text().startswith("| 1st pair")
    one = cli("classify", out / table.file[0], "--format", "csv")   # a single file: as before
    assert one.returncode == 0 and "file" in one.stdout.splitlines()[0]


# --------------------------------------------------------------------------------------------
# Dask

def test_dask_missing_says_how_to_install(tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "distributed", None)
    path = sweep_file(tmp_path, "sweep:\n  grid: {seed: [0]}\n")
    with pytest.raises(SweepError, match=r"pip install 'gaitsim\[dask\]'"):
        run_sweep(path, out=tmp_path / "out", executor="dask", scheduler="tcp://127.0.0.1:1", progress=False)


def test_remote_job_ships_the_urdf(tmp_path):
    urdf = tmp_path / "q.urdf"
    urdf.write_text(Path(load_config(SMOKE).urdf_path()).read_text())
    cfg = load_config(SMOKE, ["duration=0.3", f"model.urdf={urdf}"])
    text = urdf.read_text()
    urdf.unlink()   # as on a worker without this filesystem
    outcome = _remote_job(cfg, text)
    assert outcome["status"] == "ok" and outcome["attrs"]["config"] == cfg.to_yaml()
    assert len(outcome["traces"]["time"]) > 0


def test_dask_local_cluster(tmp_path):
    distributed = pytest.importorskip("distributed")
    path = sweep_file(tmp_path, "sweep:\n  grid: {seed: [0, 1, 2]}\n")
    ref = run_sweep(path, out=tmp_path / "ref", executor="serial", progress=False)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        df = run_sweep(path, out=tmp_path / "dask", executor="dask", scheduler=cluster.scheduler_address,
                       progress=False)
    assert (df.status == "ok").all() and df.attrs["sweep"]["ran"] == 3
    assert list(df.file) == list(ref.file)
    for f in df.file:
        a, _ = read_episode(tmp_path / "dask" / f)
        b, _ = read_episode(tmp_path / "ref" / f)
        assert all(a[k].tobytes() == b[k].tobytes() for k in TRACES)
    assert_folder_consistent(tmp_path / "dask", 3)


def test_a_script_without_main_guard_can_run_a_sweep(tmp_path):
    """Workers do not re-run the calling script (which would start the sweep again in each)."""
    path = sweep_file(tmp_path, "sweep:\n  grid: {seed: [0, 1, 2]}\n", duration=0.3)
    script = tmp_path / "notebook_like.py"
    script.write_text("from gaitsim.sweep import run_sweep\n"
                      f"df = run_sweep({str(path)!r}, out={str(tmp_path / 'out')!r}, workers=2, progress=False)\n"
                      "print(sorted(set(df.status)))\n")
    r = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "['ok']", r.stdout + r.stderr


def test_longest_episodes_run_first_and_the_manifest_keeps_the_grid_order(tmp_path, monkeypatch):
    """The pool is handed the longest episodes first (no worker left alone with a long ramp at the end);
    the manifest lists the episodes in the sweep's own order."""
    import gaitsim.sweep as sweep_mod
    ran = []
    real = sweep_mod.run_one
    monkeypatch.setattr(sweep_mod, "run_one", lambda cfg, path, stop=None: ran.append(cfg.duration) or real(cfg, path, stop))
    path = sweep_file(tmp_path, "sweep:\n  grid: {duration: [0.2, 0.6, 0.4]}\n")
    df = run_sweep(path, out=tmp_path / "out", executor="serial", progress=False)
    assert ran == [0.6, 0.4, 0.2]
    assert list(df.episode) == ["duration=0.2", "duration=0.6", "duration=0.4"]


def test_config_text_is_what_pure_python_pyyaml_writes():
    """Episode files are named by the hash of the config's YAML text (config_hash), and the text is in
    every HDF5 file: the faster libyaml emitter must write the same text, or finished episodes would be
    run again under new names."""
    import yaml
    for ep in load_sweep(ROOT / "configs" / "paper.yaml").episodes:
        cfg = ep.config
        assert cfg.to_yaml() == yaml.safe_dump(cfg.model_dump(mode="json"), sort_keys=False), ep.name
