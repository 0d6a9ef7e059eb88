"""One episode: sense -> control -> actuate -> step -> record, until done, fallen or diverged."""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from operator import add
from pathlib import Path

import numpy as np

import gaitsim
from gaitsim.body import Body
from gaitsim.config import EpisodeConfig, SpeedRamp
from gaitsim.controller import SpeedPath, control_step, initial_controller_state
from gaitsim.record import TraceBuffer, write_episode
from gaitsim.sensor_noise import load_noise_for


URDF_TEXT_LIMIT = 48_000  # bytes: an HDF5 attribute in the default (compact) layout holds at most 64 KiB


@dataclass
class EpisodeResult:
    config: EpisodeConfig
    traces: dict[str, np.ndarray]
    status: str                 # ok | fell | diverged | interrupted
    end_time: float             # s, simulated time reached
    reason: str = ""
    physics: dict = field(default_factory=dict)
    wall_time: float = 0.0      # s
    steps: int = 0

    @property
    def steps_per_second(self) -> float:
        return self.steps / self.wall_time if self.wall_time > 0 else float("nan")

    def attrs(self) -> dict:
        return {
            "config": self.config.to_yaml(), "seed": self.config.seed, "status": self.status,
            "end_time": self.end_time, "reason": self.reason, "name": self.config.name,
            "physics": self.physics, "versions": versions(), "wall_time": self.wall_time,
            **self.model_attrs(),
        }

    def model_attrs(self) -> dict:
        """The body the episode ran: its URDF's file name, SHA-256 and text, so a file can be rerun
        (and told apart) after the shipped body changes; ``config`` names it only as ``model.urdf: null``."""
        from gaitsim.provenance import file_digest
        path = self.config.urdf_path()
        out = {"urdf": path.name, "urdf_sha256": file_digest(path)}
        if path.stat().st_size <= URDF_TEXT_LIMIT:
            out["urdf_text"] = path.read_text(errors="replace")
        return out

    def save(self, path: str | Path) -> Path:
        return write_episode(path, self.traces, self.attrs())


def versions() -> dict:
    import h5py
    from gaitsim._quiet import pybullet as pb
    from importlib.metadata import version
    from gaitsim.provenance import git_commit, source_digest
    return {"gaitsim": gaitsim.__version__, "source_sha256": source_digest(), "git_commit": git_commit(),
            "pybullet": version("pybullet"), "pybullet_api": pb.getAPIVersion(),
            "numpy": np.__version__, "h5py": h5py.__version__}


def _finite(*values) -> bool:
    return all(math.isfinite(v) for v in values)


def _nonfinite(sen) -> str:
    """Which sensed quantities are NaN or infinite (the 'diverged' reason)."""
    bad = [name for name in ("x", "z", "pitch", "vx", "hip", "length", "load")
           if not _finite(*(getattr(sen, name) if isinstance(getattr(sen, name), tuple) else (getattr(sen, name),)))]
    if not bad:
        return "state beyond floating point range (sum of the sensed values overflows)"
    return ("non-finite contact force (load)" if bad == ["load"] else f"non-finite state ({', '.join(bad)})")


def _body(cfg: EpisodeConfig):
    """The body in the engine the config names (``physics.engine``); all have the same methods."""
    if cfg.physics.engine == "mujoco":
        from gaitsim.body_mujoco import MujocoBody   # imported here: mujoco is an optional dependency
        return MujocoBody(cfg)
    if cfg.physics.engine == "dart":
        from gaitsim.body_dart import DartBody   # imported here: dartpy is an optional dependency
        return DartBody(cfg)
    return Body(cfg)


def run_episode(cfg: EpisodeConfig, stop=None) -> EpisodeResult:
    """Run one episode headless. ``stop()`` returning True ends it early (Ctrl-C handling)."""
    dt = cfg.physics.timestep
    n_steps = int(round(cfg.duration / dt))
    every = max(1, int(1.0 / (cfg.physics.record_rate * dt)))
    buf = TraceBuffer()
    sample = buf.add
    term = cfg.termination
    varies = cfg.speed_varies
    ramp = isinstance(cfg.speed, SpeedRamp)
    t_fixed = float('inf') if ramp else cfg.initial.startup  # after this the speed parameters are constant
    kick = cfg.perturbation
    kick_step = -1 if kick.time is None else int(round(kick.time / dt))
    pushed = bool(kick.push or kick.pitch_damping)   # an external force or torque on the base chain
    with _body(cfg) as body:
        st_len = cfg.pd.stance.length_target
        ini = cfg.initial
        # legs start at ini.hip from the vertical whatever the pitch (hip joint = leg angle + pitch)
        height = ini.height or body.standing_height(st_len, ini.hip, ini.pitch)
        body.reset(height, ini.pitch, cfg.speed_at(0.0) if ini.vx is None else ini.vx, ini.hip + ini.pitch, st_len)
        state = initial_controller_state(cfg)
        noise = load_noise_for(cfg)   # None unless feedback.load_noise > 0
        path = SpeedPath(cfg)
        params = path(cfg.speed_at(0.0))
        # the target speed once it no longer varies: speed_at(t) is the config's speed after the start-up
        steady = None if ramp else float(cfg.speed)
        status, reason, t = "ok", "", 0.0
        n_acc, load_acc, fed_acc = 0, (0.0,) * 4, (0.0,) * 4   # steps and load sums since the last sample
        t0 = time.perf_counter()
        step = 0
        for step in range(n_steps):
            t = step * dt
            if varies and t <= t_fixed + dt:
                target = cfg.speed_at(t)
                params = path(target)
            else:
                target = steady
            if step == kick_step:
                body.kick_pitch_rate(kick.pitch_rate)
            sen = body.sense()
            # one sum, not finite when any term is not (NaN and inf propagate) or the state is beyond 1e308
            if not math.isfinite(sen.x + sen.z + sen.pitch + sen.vx + sum(sen.hip) + sum(sen.length) + sum(sen.load)):
                status, reason = "diverged", _nonfinite(sen)
                break
            if sen.z < term.min_height or abs(sen.pitch) > term.max_pitch:
                status = "fell"
                reason = (f"torso height {sen.z:.4g} m < termination.min_height {term.min_height:.4g} m"
                          if sen.z < term.min_height else
                          f"|pitch| {abs(sen.pitch):.4g} rad > termination.max_pitch {term.max_pitch:.4g} rad")
                break
            # the CPG gets the loads as the sensors read them; the record keeps the physical force
            fed = sen if noise is None else sen._replace(load=noise.add(sen.load))
            state, cmd = control_step(state, fed, params, dt)
            # the loads are recorded as means over the steps since the last sample: a rigid landing's
            # 1-2 ms spike, sampled at one step in four, aliases (the mean load off by up to 17%: docs/hdf5.md)
            n_acc += 1
            load_acc = tuple(map(add, load_acc, sen.load))
            fed_acc = tuple(map(add, fed_acc, state.load_filtered))
            if step % every == 0:   # one value per trace, in gaitsim.record.TRACES order
                sample((t, sen.x, sen.z, sen.pitch, sen.vx, target,
                        tuple(a / n_acc for a in load_acc), tuple(a / n_acc for a in fed_acc), sen.contact,
                        cmd.swing, sen.hip, sen.length, cmd.hip_torque, cmd.knee_force,
                        state.cpg.yf, state.cpg.ye))
                n_acc, load_acc, fed_acc = 0, (0.0,) * 4, (0.0,) * 4
            if pushed:
                body.actuate(cmd.hip_torque, cmd.knee_force, kick.push_at(t), kick.pitch_torque_at(t, sen.pitch_rate))
            else:
                body.actuate(cmd.hip_torque, cmd.knee_force)
            body.step()
            if stop is not None and step % 1000 == 0 and stop():
                status, reason = "interrupted", "stopped by the user"
                break
        else:
            t = n_steps * dt
            step = n_steps
        wall = time.perf_counter() - t0
        physics = body.physics_settings()
    physics["record_rate"] = 1.0 / (every * dt)
    physics["load_record"] = "interval mean"   # absent in files made before the loads were averaged (docs/hdf5.md)
    return EpisodeResult(cfg, buf.arrays(), status, t, reason, physics, wall, step)
