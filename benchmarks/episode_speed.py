"""Speed of the episode loop against bare PyBullet stepping, sweep throughput, HDF5 and classify cost.

    python benchmarks/episode_speed.py                 # defaults: trot.yaml, 20 s episodes, 5 repeats
    python benchmarks/episode_speed.py --quick         # a smaller run (CI smoke)

In one run it times, as medians of ``--repeats`` repeats:

1. bare ``stepSimulation`` loop of the same model (gaitsim.body.Body), constant torques
   (hips 0, knees a constant force), and a *replay* loop: the torques an episode commanded,
   re-applied step by step (``setJointMotorControlArray`` + ``stepSimulation``), which
   reproduces the episode's motion and contacts exactly without sensing or control;
2. gaitsim's full episode loop (``run_episode``): rate and ratio to both bare rates;
3. HDF5 writing (``write_episode``, as a sweep worker does it) as a share of the episode's time;
4. sweep throughput (``gaitsim.sweep.run_sweep``, process pool) with 1 and 2 workers;
5. ``gaitsim classify DIR`` of a sweep folder of ``--classify-files`` episode files.

Targets (reported, not asserted): episode loop >= 0.8 x bare; 2 workers >= 1.7 x one;
HDF5 <= 2 % of an episode's time; classify of 500 files < 30 s.
"""
from __future__ import annotations

import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def median(xs):
    return statistics.median(xs)


def _reset_like_run_episode(body, cfg) -> None:
    """The initial state run_episode starts from (gaitsim/episode.py)."""
    st = cfg.pd.stance.length_target
    ini = cfg.initial
    vx = getattr(ini, "vx", None)
    body.reset(ini.height or body.standing_height(st, ini.hip), ini.pitch,
               cfg.speed_at(0.0) if vx is None else vx, ini.hip, st)


def bare_rate(cfg, steps: int, knee_force: float) -> float:
    from gaitsim._quiet import pybullet as pb
    from gaitsim.body import Body
    with Body(cfg) as body:
        _reset_like_run_episode(body, cfg)
        body.actuate([0.0] * 4, [knee_force] * 4)
        c = body.client
        t0 = time.perf_counter()
        for _ in range(steps):
            pb.stepSimulation(physicsClientId=c)
        return steps / (time.perf_counter() - t0)


def replay_rate(cfg, hip_torque, knee_force) -> tuple[float, float]:
    """Re-apply recorded per-step torques; returns (steps/s, final torso x)."""
    from gaitsim._quiet import pybullet as pb
    from gaitsim.body import Body
    with Body(cfg) as body:
        _reset_like_run_episode(body, cfg)
        c, r, joints = body.client, body.robot, body.hips + body.knees
        torque = pb.TORQUE_CONTROL
        # the last recorded row was sensed before its own step: replay up to it, then sense
        forces = [list(h) + list(k) for h, k in zip(hip_torque.tolist(), knee_force.tolist())][:-1]
        t0 = time.perf_counter()
        for f in forces:
            pb.setJointMotorControlArray(r, joints, torque, forces=f, physicsClientId=c)
            pb.stepSimulation(physicsClientId=c)
        rate = len(forces) / (time.perf_counter() - t0)
        return rate, body.sense().x


def _save_without_fsync(res, path: Path) -> float:
    """Seconds to write with os.fsync made a no-op: the share of the write that is the fsync."""
    import gaitsim.atomic as atomic
    import gaitsim.record as record
    real = atomic.os.fsync
    atomic.os.fsync = lambda fd: None
    attrs = res.attrs()
    try:
        t0 = time.perf_counter()
        record.write_episode(path, res.traces, attrs)
        return time.perf_counter() - t0
    finally:
        atomic.os.fsync = real


def _sweep_file(base: Path, duration: float, episodes: int, tmp: Path) -> Path:
    path = tmp / "bench_sweep.yaml"
    path.write_text(f"base: {base}\nduration: {duration}\nsweep:\n  grid: {{seed: {list(range(episodes))}}}\n")
    return path


def sweep_once(cfgfile: Path, workers: int, tmp: Path) -> float:
    """Wall seconds of one forced run of the sweep with ``workers`` processes."""
    from gaitsim.sweep import run_sweep
    t0 = time.perf_counter()
    df = run_sweep(cfgfile, out=tmp / f"sweep_w{workers}", workers=workers, force=True, progress=False)
    wall = time.perf_counter() - t0
    assert (df.status == "ok").all(), df[["episode", "status", "reason"]]
    return wall, float(df.wall_time.median())


def sweep_throughput(base: Path, duration: float, episodes: int, repeats: int, tmp: Path) -> dict:
    """1 and 2 workers, interleaved repeat by repeat (so a load change elsewhere hits both)."""
    cfgfile = _sweep_file(base, duration, episodes, tmp)
    walls, loops = {1: [], 2: []}, {1: [], 2: []}
    for _ in range(repeats):
        for w in (1, 2):
            wall, loop = sweep_once(cfgfile, w, tmp)
            walls[w].append(wall)
            loops[w].append(loop)
    out = {}
    for w, ws in walls.items():
        wall = median(ws)
        out[w] = {"episodes_per_s": episodes / wall, "wall_s": wall, "sim_s_per_wall_s": episodes * duration / wall,
                  "walls": ws, "episode_loop_s": median(loops[w])}
    return out


def classify_time(src_file: Path, n: int, tmp: Path) -> float:
    """A sweep folder of ``n`` copies of one episode file; time ``gaitsim classify DIR``."""
    import pandas as pd
    folder = tmp / "classify"
    folder.mkdir(exist_ok=True)
    rows = []
    for i in range(n):
        name = f"{i:012x}.h5"
        shutil.copyfile(src_file, folder / name)
        rows.append({"episode": f"seed={i}", "hash": f"{i:012x}", "file": name, "status": "ok", "reason": "",
                     "seed": i})
    pd.DataFrame(rows).to_csv(folder / "manifest.csv", index=False)
    (folder / "sweep.json").write_text(json.dumps({"swept_keys": ["seed"]}))
    t0 = time.perf_counter()
    r = subprocess.run([sys.executable, "-m", "gaitsim_cli.main", "classify", str(folder), "--format", "csv"],
                       capture_output=True, text=True)
    wall = time.perf_counter() - t0
    if r.returncode != 0:
        raise RuntimeError(r.stderr)
    return wall


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--config", default=str(ROOT / "configs" / "trot.yaml"))
    ap.add_argument("--duration", type=float, default=20.0, help="episode length for the loop timings, s")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--sweep-episodes", type=int, default=8)
    ap.add_argument("--sweep-duration", type=float, default=20.0)
    ap.add_argument("--sweep-repeats", type=int, default=3)
    ap.add_argument("--classify-files", type=int, default=500)
    ap.add_argument("--classify-duration", type=float, default=20.0, help="length of the copied episode, s")
    ap.add_argument("--knee-force", type=float, default=20.0, help="constant knee force of the bare loop, N")
    ap.add_argument("--quick", action="store_true", help="small numbers, for a smoke check")
    ap.add_argument("--json", help="also write the figures to this JSON file")
    a = ap.parse_args(argv)
    if a.quick:
        a.duration, a.repeats, a.sweep_episodes, a.sweep_duration, a.sweep_repeats = 2.0, 2, 4, 1.0, 1
        a.classify_files, a.classify_duration = 50, 5.0

    from gaitsim.config import load_config
    from gaitsim.episode import run_episode
    from gaitsim.record import write_episode

    cfg = load_config(a.config, [f"duration={a.duration}"])
    steps = int(round(a.duration / cfg.physics.timestep))
    run_episode(load_config(a.config, ["duration=0.5"]))  # warm caches

    # per-step torques of this episode, for the replay loop
    rec = run_episode(load_config(a.config, [f"duration={a.duration}",
                                             f"physics.record_rate={1.0 / cfg.physics.timestep}"]))
    assert rec.status == "ok", rec.reason
    ht, kf = rec.traces["legs/hip_torque"], rec.traces["legs/knee_force"]

    bare, replay, episode, write_share, write_s, wall_s, nosync_s, attrs_s = [], [], [], [], [], [], [], []
    replay_x = None
    with tempfile.TemporaryDirectory(prefix="gaitsim-bench-") as d:
        tmp = Path(d)
        for i in range(a.repeats):
            bare.append(bare_rate(cfg, steps, a.knee_force))
            rate, replay_x = replay_rate(cfg, ht, kf)
            replay.append(rate)
            res = run_episode(cfg)
            episode.append(res.steps_per_second)
            t0 = time.perf_counter()
            attrs = res.attrs()          # the file's attributes (versions() looks up package metadata)
            t1 = time.perf_counter()
            write_episode(tmp / f"ep{i}.h5", res.traces, attrs)   # what the sweep times as write_time
            w = time.perf_counter() - t1
            attrs_s.append(t1 - t0)
            write_s.append(w)
            wall_s.append(res.wall_time)
            write_share.append(w / (res.wall_time + w))
            nosync_s.append(_save_without_fsync(res, tmp / f"nosync{i}.h5"))
        same = replay_x == float(rec.traces["body/x"][-1])

        load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
        sw = sweep_throughput(Path(a.config).resolve(), a.sweep_duration, a.sweep_episodes, a.sweep_repeats, tmp)
        sw1, sw2 = sw[1], sw[2]
        load_after = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")

        long = run_episode(load_config(a.config, [f"duration={a.classify_duration}"]))
        src = long.save(tmp / "long.h5")
        t_classify = classify_time(src, a.classify_files, tmp)

    fig = {
        "config": a.config, "episode_duration_s": a.duration, "repeats": a.repeats, "cpus": os.cpu_count(),
        "load_average_1min_before_sweeps": load, "load_average_1min_after_sweeps": load_after,
        "bare_step_rate": median(bare), "replay_step_rate": median(replay), "replay_reproduces_episode": same,
        "episode_loop_rate": median(episode),
        "ratio_episode_to_bare": median(episode) / median(bare),
        "ratio_episode_to_replay": median(episode) / median(replay),
        "hdf5_write_s": median(write_s), "episode_wall_s": median(wall_s), "hdf5_share": median(write_share),
        "hdf5_write_without_fsync_s": median(nosync_s), "attrs_s": median(attrs_s),
        "sweep_1_worker": sw1, "sweep_2_workers": sw2,
        "sweep_speedup_2_vs_1": sw2["episodes_per_s"] / sw1["episodes_per_s"],
        "classify_files": a.classify_files, "classify_episode_s": a.classify_duration, "classify_wall_s": t_classify,
    }
    ok = lambda c: "ok" if c else "BELOW TARGET"  # noqa: E731
    print(f"model                 {a.config}, {a.duration:g} s episodes, median of {a.repeats}, {os.cpu_count()} CPUs")
    print(f"bare stepSimulation   {fig['bare_step_rate']:10,.0f} steps/s  (constant torques)")
    print(f"replay (step+torques) {fig['replay_step_rate']:10,.0f} steps/s  (the episode's torques; "
          f"{'same motion' if same else 'motion differs'})")
    print(f"episode loop          {fig['episode_loop_rate']:10,.0f} steps/s  (run_episode)")
    print(f"ratio episode/bare    {fig['ratio_episode_to_bare']:10.2f}   target >= 0.8: "
          f"{ok(fig['ratio_episode_to_bare'] >= 0.8)}")
    print(f"ratio episode/replay  {fig['ratio_episode_to_replay']:10.2f}")
    print(f"HDF5 write            {fig['hdf5_write_s'] * 1e3:10.1f} ms of {fig['episode_wall_s']:.2f} s = "
          f"{100 * fig['hdf5_share']:.2f} %   target <= 2 %: {ok(fig['hdf5_share'] <= 0.02)}")
    print(f"  without fsync       {fig['hdf5_write_without_fsync_s'] * 1e3:10.1f} ms "
          f"({100 * fig['hdf5_write_without_fsync_s'] / fig['episode_wall_s']:.2f} %; the difference is the fsync)")
    print(f"  (+ attrs()          {fig['attrs_s'] * 1e3:10.1f} ms once per episode: config YAML, package versions)")
    print(f"sweep, 1 worker       {sw1['episodes_per_s']:10.2f} episodes/s  ({a.sweep_episodes} x {a.sweep_duration:g} s, "
          f"{sw1['wall_s']:.2f} s wall, {sw1['sim_s_per_wall_s']:.1f} sim-s/s)")
    print(f"sweep, 2 workers      {sw2['episodes_per_s']:10.2f} episodes/s  ({sw2['wall_s']:.2f} s wall, "
          f"{sw2['sim_s_per_wall_s']:.1f} sim-s/s)")
    print(f"speed-up 2 vs 1       {fig['sweep_speedup_2_vs_1']:10.2f} x   target >= 1.7: "
          f"{ok(fig['sweep_speedup_2_vs_1'] >= 1.7)}  (1-min load average before/after: {load:.2f}/{load_after:.2f})")
    print(f"  episode loop in a worker: {sw1['episode_loop_s']:.3f} s with 1 worker, {sw2['episode_loop_s']:.3f} s with 2 "
          f"(equal when the second core is free)")
    print(f"classify {a.classify_files} files    {t_classify:10.2f} s  ({a.classify_duration:g} s episodes, "
          f"gaitsim classify DIR)   target < 30 s: {ok(t_classify < 30)}")
    if a.json:
        Path(a.json).write_text(json.dumps(fig, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
