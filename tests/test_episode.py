"""Episodes end to end: the file layout, determinism, every shipped config, a trot."""
import re
import subprocess
import sys

import h5py
import numpy as np
import pytest

from gaitsim import run_episode
from gaitsim.analysis import classify_file
from gaitsim.config import load_config
from gaitsim.record import TRACES
from tests.conftest import ROOT

CONFIGS = sorted((ROOT / "configs").glob("*.yaml")) + sorted((ROOT / "studies").glob("*.yaml"))
# a sweep config is one with a top-level sweep: block (the word in a comment does not make one)
EPISODE_CONFIGS = [p for p in CONFIGS if not re.search(r"^sweep:", p.read_text(), re.M)]


@pytest.fixture(scope="module")
def smoke_file(tmp_path_factory):
    cfg = load_config(ROOT / "configs" / "smoke.yaml")
    path = tmp_path_factory.mktemp("ep") / "smoke.h5"
    run_episode(cfg).save(path)
    return path


def test_smoke_file_has_documented_layout(smoke_file):
    with h5py.File(smoke_file) as f:
        for name, (per_leg, _, unit, _) in TRACES.items():
            ds = f[name]
            assert ds.shape[0] == f["time"].shape[0]
            assert ds.ndim == (2 if per_leg else 1)
            assert ds.attrs["unit"] == unit
        assert f.attrs["legs"] == "LF,RF,LH,RH"
        for key in ("config", "seed", "status", "versions", "physics", "end_time"):
            assert key in f.attrs
        assert f.attrs["status"] == "ok"
        rate = 1.0 / np.median(np.diff(f["time"][()]))
        assert rate >= 200
        assert "nose-down" in f["body/pitch"].attrs["description"]


def test_a_file_names_the_code_and_the_body_that_made_it(smoke_file):
    """versions carries the digest of the trace-making modules; the URDF travels by name, digest and text."""
    import hashlib
    import json
    from gaitsim.model import bundled_urdf
    from gaitsim.provenance import source_digest
    with h5py.File(smoke_file) as f:
        versions = json.loads(f.attrs["versions"])
        assert versions["source_sha256"] == source_digest() and len(source_digest()) == 64
        data = bundled_urdf().read_bytes()
        assert f.attrs["urdf"] == "quadruped.urdf"
        assert f.attrs["urdf_sha256"] == hashlib.sha256(data).hexdigest()
        assert f.attrs["urdf_text"] == data.decode()


def test_same_seed_same_traces_different_seed_differs():
    cfg = load_config(ROOT / "configs" / "smoke.yaml", ["duration=1"])
    a, b = run_episode(cfg), run_episode(cfg)
    for k in a.traces:
        assert np.array_equal(a.traces[k], b.traces[k]), k
    c = run_episode(load_config(ROOT / "configs" / "smoke.yaml", ["duration=1", "seed=7"]))
    assert not np.array_equal(a.traces["cpg/flexor"], c.traces["cpg/flexor"])


SWEEP_CONFIGS = [p for p in CONFIGS if p not in EPISODE_CONFIGS]


def test_a_pitch_kick_adds_its_rate_at_its_time_and_nothing_before():
    """perturbation: the traces match the unkicked run up to the kick, then pitch drifts at +0.5 rad/s."""
    base = ["duration=1.2", "speed=1.08"]
    a = run_episode(load_config(ROOT / "configs" / "model.yaml", base))
    b = run_episode(load_config(ROOT / "configs" / "model.yaml", base + ["perturbation.time=1.0",
                                                                         "perturbation.pitch_rate=0.5"]))
    t, d = a.traces["time"], b.traces["body/pitch"] - a.traces["body/pitch"]
    assert np.array_equal(d[t <= 1.0], np.zeros((t <= 1.0).sum()))
    i = np.searchsorted(t, 1.01)
    assert 0.7 * 0.5 * (t[i] - 1.0) < d[i] < 1.3 * 0.5 * (t[i] - 1.0), d[i]   # nose-down, 0.5 rad/s


def test_a_push_accelerates_the_body_by_f_over_m():
    """perturbation.push: dropped from 1 m (no ground contact for 0.3 s), 7 N forward from 0.1 to 0.25 s gives the
    7.0 kg body 1 m/s^2, then nothing; it acts at the torso's pitch hinge, above the legs, so it tips the body nose-down."""
    base = ["duration=0.3", "speed=1.08", "initial.height=1.0", "initial.startup=0"]
    a = run_episode(load_config(ROOT / "configs" / "model.yaml", base))
    b = run_episode(load_config(ROOT / "configs" / "model.yaml", base + ["perturbation.push=7.0",
                                                                         "perturbation.push_from=0.1",
                                                                         "perturbation.push_until=0.25"]))
    t = a.traces["time"]
    assert not b.traces["legs/contact"].any()
    dv = b.traces["body/vx"] - a.traces["body/vx"]
    assert np.array_equal(dv[t < 0.1], np.zeros((t < 0.1).sum()))
    late = (t > 0.15) & (t < 0.25)
    slope = np.polyfit(t[late], dv[late], 1)[0]
    assert 0.85 < slope < 1.15, slope
    after = t > 0.26   # released: the body coasts (no ground yet) with the 0.15 m/s it gained, no more
    assert abs(dv[after].mean() - 0.15) < 0.03 and dv[after].max() < 0.17, dv[after]
    dpitch = b.traces["body/pitch"] - a.traces["body/pitch"]
    assert np.array_equal(dpitch[t < 0.1], np.zeros((t < 0.1).sum()))
    assert 0.005 < dpitch[-1] < 0.1, dpitch[-1]   # nose-down (positive), small


def test_an_episode_without_two_strides_has_every_summary_column():
    """summarize: the row of an episode too short for two strides after the warm-up has the same keys as a full one."""
    from gaitsim.analysis import summarize
    cfg = ROOT / "configs" / "model.yaml"
    full = run_episode(load_config(cfg, ["duration=4", "speed=0.74", "feedback.k2=0", "analysis.warmup=1"]))
    short = run_episode(load_config(cfg, ["duration=2", "speed=0.35", "analysis.warmup=1"]))
    a, b = summarize(full.traces, full.attrs()), summarize(short.traces, short.attrs())
    assert a["strides"] >= 2 > b["strides"] and b["gait"] == "none"
    assert set(a) == set(b)


def test_an_episode_ending_before_the_warm_up_still_names_its_target_speed():
    """summarize: with no sample after the warm-up (an episode that fell early) speed_target is the configured one,
    a ramp's averaged over what would have been the analysed window, not NaN."""
    import yaml
    from gaitsim.analysis import summarize
    from gaitsim.analysis.summary import planned_target
    short = run_episode(load_config(ROOT / "configs" / "model.yaml", ["duration=0.5", "speed=1.3"]))
    row = summarize(short.traces, short.attrs())
    assert row["gait"] == "none" and row["speed_target"] == 1.3
    assert short.traces["body/speed_target"][-1] != 1.3     # still in the start-up blend, so not read from the trace
    ramp = {"config": yaml.safe_dump({"duration": 15.0, "speed": {"start": 1.0, "end": 2.0, "accel": 0.1,
                                                                  "hold": 5.0}})}
    assert abs(planned_target(ramp, 5.0) - 1.5) < 1e-9    # 1.0 -> 2.0 over 5-15 s
    assert np.isnan(planned_target({}, 5.0))


def test_a_pitch_damper_slows_the_body_s_turning_from_its_start_and_not_before():
    """perturbation.pitch_damping: in the air (dropped from 1 m) the swinging legs turn the torso back and forth; an
    external torque against the pitch rate from 0.1 s on leaves the traces as they are before then and shrinks the
    turning after, the more the larger the damping."""
    base = ["duration=0.3", "speed=1.08", "initial.height=1.0", "initial.startup=0"]
    free = run_episode(load_config(ROOT / "configs" / "model.yaml", base))
    t = free.traces["time"]
    rms = {}
    for c in (0.0, 2.0, 8.0):
        r = free if c == 0 else run_episode(load_config(ROOT / "configs" / "model.yaml", base + [
            f"perturbation.pitch_damping={c}", "perturbation.push_from=0.1"]))
        assert not r.traces["legs/contact"].any()
        assert np.array_equal(r.traces["body/pitch"][t < 0.1], free.traces["body/pitch"][t < 0.1])
        rate = np.gradient(r.traces["body/pitch"], t)
        rms[c] = np.sqrt(np.mean(rate[t > 0.1] ** 2))
    assert rms[8.0] < 0.8 * rms[2.0] < 0.8 * 0.95 * rms[0.0], rms


def test_a_forward_push_moves_the_load_from_the_hind_feet_to_the_fore_feet():
    """Moments about the centre of mass: a steady forward push F at the hinge height h, balanced by the feet's
    friction, moves 2 F h / L of load from the hind to the fore feet (L the fore-hind spacing, 0.24 m at the
    hips); walking at 0.23 m/s, +-2 N. The physics behind the deceleration's walk (docs/reproduction.md, gap 5)."""
    base = ["duration=8", "speed=0.23", "initial.startup=0"]
    shift, h = {}, []
    for push in (-2.0, 2.0):
        r = run_episode(load_config(ROOT / "configs" / "model.yaml", base + [f"perturbation.push={push}"]))
        assert r.status == "ok", r.reason
        t, load = r.traces["time"], r.traces["legs/load"]
        late = t > 3.0
        shift[push] = (load[late, 2] + load[late, 3] - load[late, 0] - load[late, 1]).mean()   # hind - fore
        h.append(r.traces["body/z"][late].mean())
    per_newton = (shift[2.0] - shift[-2.0]) / 4.0
    predicted = -2 * np.mean(h) / 0.24
    assert 0.8 * predicted > per_newton > 1.5 * predicted, (per_newton, predicted)


def test_the_recorded_load_is_the_mean_of_every_step_since_the_last_sample():
    """At 500 Hz (one physics step in four) each load row is the mean of the four per-step loads ending at
    its time, so a 1-2 ms landing spike keeps its impulse: running at 2.7 m/s, the feet carry the body's
    weight on average (a sample of one step in four had been off by up to 17%)."""
    base = ["speed=2.7", "duration=6"]
    cfg = load_config(ROOT / "configs" / "model.yaml", base)
    dt = cfg.physics.timestep
    n = int(round(1 / (cfg.physics.record_rate * dt)))
    assert n == 4
    fine = run_episode(load_config(ROOT / "configs" / "model.yaml", base + [f"physics.record_rate={1 / dt}"]))
    coarse = run_episode(cfg)
    f, c = fine.traces, coarse.traces
    assert np.array_equal(c["time"], f["time"][::n])
    for key in ("legs/load", "legs/load_feedback"):
        blocks = f[key][1:1 + n * (len(c["time"]) - 1)].reshape(-1, n, 4).mean(axis=1)
        np.testing.assert_allclose(c[key][1:], blocks, rtol=1e-12, atol=1e-9)
        assert np.array_equal(c[key][0], f[key][0])
    assert coarse.physics["load_record"] == "interval mean"
    # with a low-pass the load fed to the CPG differs from the load: its own per-step values are averaged
    lp = ["feedback.load_filter_tau=0.005", "duration=1"]
    fine = run_episode(load_config(ROOT / "configs" / "model.yaml", base + lp + [f"physics.record_rate={1 / dt}"]))
    lpc = run_episode(load_config(ROOT / "configs" / "model.yaml", base + lp)).traces
    fed = fine.traces["legs/load_feedback"]
    assert not np.allclose(fed, fine.traces["legs/load"], atol=1.0)
    blocks = fed[1:1 + n * (len(lpc["time"]) - 1)].reshape(-1, n, 4).mean(axis=1)
    np.testing.assert_allclose(lpc["legs/load_feedback"][1:], blocks, rtol=1e-12, atol=1e-9)
    late = c["time"] > 2.0
    weight = 7.0 * cfg.physics.gravity   # the URDF's 7.0 kg (tests/test_model.py)
    assert abs(c["legs/load"][late].sum(axis=1).mean() - weight) < 0.01 * weight


@pytest.mark.filterwarnings("error")
@pytest.mark.parametrize("path", EPISODE_CONFIGS, ids=lambda p: p.name)
def test_every_shipped_config_loads_and_steps(path):
    """Every shipped episode config (and so the URDF it names) loads and steps 1 s, no warning, no NaN."""
    cfg = load_config(path, ["duration=1"])
    r = run_episode(cfg)
    assert r.status == "ok", r.reason
    for k, v in r.traces.items():
        if v.dtype.kind == "f":
            assert np.isfinite(v).all(), k


def test_trot_without_load_feedback(tmp_path):
    cfg = load_config(ROOT / "configs" / "trot.yaml", ["duration=10", "analysis.warmup=3"])
    path = run_episode(cfg).save(tmp_path / "trot.h5")
    row = classify_file(path)
    assert row["status"] == "ok"
    assert abs(row["lag1"]) < 0.05 and abs(row["lag2"]) < 0.05
    assert abs(row["rf_phase"] - 0.5) < 0.05
    assert row["gait"] == "trot"


def test_cli_run_and_classify(tmp_path):
    out = tmp_path / "s.h5"
    cmd = [sys.executable, "-m", "gaitsim_cli.main"]
    r = subprocess.run(cmd + ["run", str(ROOT / "configs" / "smoke.yaml"), "--out", str(out)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "gait" in r.stdout and out.exists()
    r = subprocess.run(cmd + ["classify", str(out), "--format", "csv"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    header = r.stdout.splitlines()[0].split(",")
    assert header[0] == "name" and "gait" in header and "lag1" in header


def test_cli_rejects_bad_key(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("speed: 1.0\nfeedbak:\n  k2: 0.1\n")
    r = subprocess.run([sys.executable, "-m", "gaitsim_cli.main", "run", str(bad), "--out", str(tmp_path / "x.h5")],
                       capture_output=True, text=True)
    assert r.returncode == 2
    assert "feedbak" in r.stderr and "did you mean 'feedback'" in r.stderr and "bad.yaml:2" in r.stderr
    assert not (tmp_path / "x.h5").exists()


@pytest.mark.filterwarnings("error")
@pytest.mark.parametrize("path", SWEEP_CONFIGS, ids=lambda p: p.name)
def test_every_shipped_sweep_config_resolves(path):
    """Every episode of every shipped sweep config validates, and its first episode steps."""
    from gaitsim.sweep import load_sweep
    sweep = load_sweep(path)
    assert len(sweep.episodes) > 0
    first = sweep.episodes[0].config.model_copy(update={"duration": 0.5})
    assert run_episode(first).status == "ok"


def test_trace_buffer_packs_in_chunks_to_the_same_arrays():
    """Samples packed every CHUNK rows give the arrays of one pack (values, dtypes, shapes); a sample
    with a value too few is refused rather than shifting every trace after it."""
    import numpy as np
    from gaitsim.record import TRACES, TraceBuffer
    rng = np.random.default_rng(0)

    def row(i):
        return tuple((rng.random(4) > 0.5).tolist() if dt == "?" else tuple(rng.random(4).tolist()) if leg
                     else float(i) for leg, dt, _, _ in TRACES.values())
    rows = [row(i) for i in range(10)]
    one, chunked = TraceBuffer(), TraceBuffer()
    chunked.CHUNK = 3
    for r in rows:
        one.add(r)
        chunked.add(r)
    a, b = one.arrays(), chunked.arrays()
    assert chunked.n == 10 and list(a) == list(TRACES)
    for k in TRACES:
        assert a[k].dtype == b[k].dtype and a[k].shape == b[k].shape == ((10, 4) if TRACES[k][0] else (10,))
        assert np.array_equal(a[k], b[k]), k
    bad = TraceBuffer()
    bad.add(rows[0][:-1])
    with pytest.raises(ValueError, match="values"):
        bad.arrays()
