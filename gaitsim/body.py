"""The physical body in PyBullet: load the URDF, lock it to the plane, sense, actuate, step.

Knows nothing of the CPG. One ``Body`` owns one DIRECT client (one per process is the
PyBullet rule of thumb; a sweep runs one per worker process).
"""
from __future__ import annotations

import ctypes
import math
import os
import re
import sys
import tempfile
from pathlib import Path

from gaitsim._quiet import pybullet as pb

from gaitsim import LEGS
from gaitsim.config import ConfigError, EpisodeConfig
from gaitsim.controller import Sensors

BASE_JOINTS = ("base_x", "base_z", "base_pitch")
REQUIRED_JOINTS = BASE_JOINTS + tuple(f"{leg}_{j}" for leg in LEGS for j in ("hip", "knee"))
EXPECTED_MASS = 7.0  # kg, the paper's total


JOINT_TYPE_NAMES = {pb.JOINT_REVOLUTE: "revolute", pb.JOINT_PRISMATIC: "prismatic", pb.JOINT_SPHERICAL: "spherical",
                    pb.JOINT_PLANAR: "planar", pb.JOINT_FIXED: "fixed"}


def height_touching_ground(hips, foot_radius: float, leg_length: float, leg_angle: float, pitch: float) -> float:
    """Torso height at which the lowest foot just touches flat ground (``Body.standing_height``), from the
    hips' (x, y, z) places in the torso frame; shared by both engines' bodies."""
    # a hip at (x, z) in the torso frame sits at z cos(p) - x sin(p) once pitched by p: nose-down
    # (p > 0) lowers the fore hips, nose-up the hind ones; with the centre of mass off the hips'
    # midpoint (model.geometry.com_x) the fore and hind hips are at different |x|, so take each
    lowest_hip = min(hz * math.cos(pitch) - hx * math.sin(pitch) for hx, _, hz in hips)
    return leg_length * math.cos(leg_angle) + foot_radius - lowest_hip


def is_revolute(joint: str) -> bool:
    """Whether a REQUIRED_JOINTS joint must be revolute (the pitch and the hips) or prismatic (x, z, knees);
    both engines' bodies refuse a model that differs."""
    return joint == "base_pitch" or joint.endswith("_hip")


def urdf_file(cfg: EpisodeConfig) -> tuple[str, Path]:
    """The config's body as (the key that names it, its URDF path), refused with a message if it is no usable file;
    every engine's body starts here."""
    source = "model.geometry" if cfg.model.geometry_changes() else "model.urdf"
    path = cfg.urdf_path()
    if not path.is_file():
        what = "is a folder, expected a URDF file" if path.is_dir() else "does not exist"
        raise ConfigError(f"{source}: {path} {what}")
    if path.stat().st_size == 0:
        raise ConfigError(f"{source}: {path} is empty, expected a URDF file")
    return source, path


def check_joints(source: str, path: Path, kinds: dict[str, str]) -> None:
    """Refuse a body whose joints (name -> 'revolute', 'prismatic' or another word, as an engine reads them) lack
    one the controller needs or give it the wrong type: a revolute knee would run another mechanism without a word."""
    missing = [n for n in REQUIRED_JOINTS if n not in kinds]
    if missing:
        raise ConfigError(f"{source}: {path}: joints {missing} missing; the controller needs {list(REQUIRED_JOINTS)}")
    wrong = [f"{n} is {kinds[n]}" for n in REQUIRED_JOINTS
             if kinds[n] != ("revolute" if is_revolute(n) else "prismatic")]
    if wrong:
        raise ConfigError(f"{source}: {path}: wrong joint types ({', '.join(wrong)}); the controller needs "
                          "prismatic base_x, base_z and knees, revolute base_pitch and hips")


class _captured_output:
    """Collect what the C library prints on stdout/stderr (Bullet's URDF parser does) into ``.text``."""

    def __enter__(self):
        self.text = ""
        try:
            sys.stdout.flush()
            sys.stderr.flush()
            self._file = tempfile.TemporaryFile()
            self._saved = [os.dup(1), os.dup(2)]
        except (AttributeError, OSError, ValueError):  # no real file descriptors: do not capture
            self._saved = None
            return self
        os.dup2(self._file.fileno(), 1)
        os.dup2(self._file.fileno(), 2)
        return self

    def __exit__(self, *exc):
        if self._saved is None:
            return False
        try:
            ctypes.CDLL(None).fflush(None)
        except (OSError, AttributeError):  # pragma: no cover - no libc (not Linux/macOS)
            pass
        os.dup2(self._saved[0], 1)
        os.dup2(self._saved[1], 2)
        for fd in self._saved:
            os.close(fd)
        self._file.seek(0)
        self.text = self._file.read().decode(errors="replace")
        self._file.close()
        return False


def _urdf_problem(log: str) -> str:
    """': not valid XML (XML_ERROR_PARSING at line 1)' etc. from Bullet's parser messages."""
    m = re.search(r"Error=(XML_\w+).*?Line number=(\d+)", log)
    if m:
        return f":{m.group(2)}: not valid XML ({m.group(1)}), cannot load it as a URDF"
    for hint in ("expected a robot element", "No links found in URDF file"):
        if hint in log:
            return f": not a usable URDF ({hint})"
    return ": cannot be loaded as a URDF (empty or not URDF)"


class Body:
    """A planar quadruped in its own PyBullet DIRECT world."""

    def __init__(self, cfg: EpisodeConfig):
        self.cfg = cfg
        ph = cfg.physics
        self.client = pb.connect(pb.DIRECT)
        c = self.client
        pb.resetSimulation(physicsClientId=c)
        pb.setGravity(0, 0, -ph.gravity, physicsClientId=c)
        pb.setPhysicsEngineParameter(fixedTimeStep=ph.timestep, numSolverIterations=ph.solver_iterations,
                                     numSubSteps=0, deterministicOverlappingPairs=1, physicsClientId=c)
        plane = pb.createCollisionShape(pb.GEOM_PLANE, physicsClientId=c)
        self.ground = pb.createMultiBody(0, plane, physicsClientId=c)
        pb.changeDynamics(self.ground, -1, lateralFriction=ph.ground_friction, physicsClientId=c)
        # errors about the model name the key it came from (a file, or a body built from model.geometry)
        try:
            self._source, path = urdf_file(cfg)
            self.robot = self._load(path)
            self._index_joints()
            self._set_dynamics()
        except BaseException:  # a bad URDF: do not leak the physics client
            self.close()
            raise

    # -- setup -----------------------------------------------------------------------------
    def _load(self, path: Path) -> int:
        with _captured_output() as log:
            try:
                robot = pb.loadURDF(str(path), useFixedBase=True, flags=pb.URDF_USE_INERTIA_FROM_FILE,
                                    physicsClientId=self.client)
            except pb.error:
                robot = None
        if robot is None:
            raise ConfigError(f"{self._source}: {path}{_urdf_problem(log.text)}")
        return robot

    def _index_joints(self) -> None:
        c, r = self.client, self.robot
        names = {pb.getJointInfo(r, j, physicsClientId=c)[1].decode(): j
                 for j in range(pb.getNumJoints(r, physicsClientId=c))}
        path = self.cfg.urdf_path()
        kinds = {n: pb.getJointInfo(r, j, physicsClientId=c)[2] for n, j in names.items()}
        check_joints(self._source, path, {n: JOINT_TYPE_NAMES.get(t, str(t)) for n, t in kinds.items()})
        self.joint = names
        self.base = [names[n] for n in BASE_JOINTS]
        self.hips = [names[f"{leg}_hip"] for leg in LEGS]
        self.knees = [names[f"{leg}_knee"] for leg in LEGS]
        self.sensed = self.base + self.hips + self.knees
        # The foot is the child link of the fixed ankle joint; fall back to the knee's child.
        self.feet = [names.get(f"{leg}_ankle", names[f"{leg}_knee"]) for leg in LEGS]
        self.foot_leg = {link: i for i, link in enumerate(self.feet)}
        self.torso = names["base_pitch"]
        dummies = {self.joint["base_x"], self.joint["base_z"]}
        for j in range(pb.getNumJoints(r, physicsClientId=c)):
            m = pb.getDynamicsInfo(r, j, physicsClientId=c)[0]
            if j not in dummies and not m > 0:
                link = pb.getJointInfo(r, j, physicsClientId=c)[12].decode()
                raise ConfigError(f"{self._source}: {path}: link '{link}' has mass {m:g} kg, expected > 0")
        mass = self.total_mass()
        if abs(mass - EXPECTED_MASS) > 0.01:
            raise ConfigError(f"{self._source}: {path}: total mass {mass:.4f} kg, expected {EXPECTED_MASS} kg (paper)")
        # Knee slider position 0 is this hip-to-foot-centre length (the URDF's upper+lower).
        hip_state = pb.getLinkState(r, self.hips[0], computeForwardKinematics=1, physicsClientId=c)
        foot_state = pb.getLinkState(r, self.feet[0], computeForwardKinematics=1, physicsClientId=c)
        self.min_leg_length = math.dist(hip_state[4], foot_state[4])
        self.foot_radius = pb.getCollisionShapeData(r, self.feet[0], physicsClientId=c)[0][3][0]

    def _set_dynamics(self) -> None:
        c, r, ph = self.client, self.robot, self.cfg.physics
        n = pb.getNumJoints(r, physicsClientId=c)
        # Every joint has a default velocity motor: switch them all off (torque control).
        pb.setJointMotorControlArray(r, list(range(n)), pb.VELOCITY_CONTROL, forces=[0.0] * n,
                                     physicsClientId=c)
        for link in range(-1, n):
            # PyBullet adds 0.04 linear/angular damping to every link by default: none here.
            pb.changeDynamics(r, link, linearDamping=0.0, angularDamping=0.0, jointDamping=0.0,
                              physicsClientId=c)
        for foot in self.feet:
            extra = {}
            if ph.contact_stiffness is not None:
                extra = dict(contactStiffness=ph.contact_stiffness, contactDamping=ph.contact_damping)
            pb.changeDynamics(r, foot, lateralFriction=ph.foot_friction, **extra, physicsClientId=c)

    def total_mass(self) -> float:
        """Mass of torso, legs and feet (the base chain's dummy links excluded)."""
        c, r = self.client, self.robot
        dummies = {self.joint["base_x"], self.joint["base_z"]}
        return sum(pb.getDynamicsInfo(r, j, physicsClientId=c)[0]
                   for j in range(pb.getNumJoints(r, physicsClientId=c)) if j not in dummies)

    # -- state -----------------------------------------------------------------------------
    def reset(self, height: float, pitch: float, vx: float, hip: float, leg_length: float) -> None:
        c, r = self.client, self.robot
        pb.resetJointState(r, self.base[0], 0.0, vx, physicsClientId=c)
        pb.resetJointState(r, self.base[1], height, 0.0, physicsClientId=c)
        pb.resetJointState(r, self.base[2], pitch, 0.0, physicsClientId=c)
        for h, k in zip(self.hips, self.knees):
            pb.resetJointState(r, h, hip, 0.0, physicsClientId=c)
            pb.resetJointState(r, k, leg_length - self.min_leg_length, 0.0, physicsClientId=c)

    def kick_pitch_rate(self, delta: float) -> None:
        """Add ``delta`` rad/s to the pitch rate of the torso and, with it, of every leg (the pitch
        hinge of the base chain carries them all): an impulsive pitch torque on the whole body."""
        c, r, j = self.client, self.robot, self.base[2]
        angle, rate = pb.getJointState(r, j, physicsClientId=c)[:2]
        pb.resetJointState(r, j, angle, rate + delta, physicsClientId=c)

    def standing_height(self, leg_length: float, leg_angle: float = 0.0, pitch: float = 0.0) -> float:
        """Torso height at which the lowest foot just touches flat ground, with every leg at
        ``leg_angle`` from the vertical and the torso pitched by ``pitch`` (nose-down positive).

        The episode passes the start's hip angle (``initial.hip``, measured from the torso) as
        ``leg_angle``; with a pitched start the legs lean with the torso, so the feet begin
        L (cos h - cos(h - p)) above the ground (0.6 mm for the main job's +-0.08 rad postures)
        and drop onto it. Left so, to keep the main job's traces."""
        hips = [pb.getJointInfo(self.robot, j, physicsClientId=self.client)[14] for j in self.hips]
        return height_touching_ground(hips, self.foot_radius, leg_length, leg_angle, pitch)

    def sense(self) -> Sensors:
        # called once per physics step: unpacked by name rather than looped (the same values)
        c, r = self.client, self.robot
        bx, bz, bp, h0, h1, h2, h3, n0, n1, n2, n3 = pb.getJointStates(r, self.sensed, physicsClientId=c)
        load = [0.0, 0.0, 0.0, 0.0]
        leg_of = self.foot_leg
        for pt in pb.getContactPoints(bodyA=r, bodyB=self.ground, physicsClientId=c):
            i = leg_of.get(pt[3])
            if i is not None:
                load[i] += pt[9]
        f0, f1, f2, f3 = load
        m = self.min_leg_length
        return Sensors(
            x=bx[0], z=bz[0], pitch=bp[0], vx=bx[1], pitch_rate=bp[1],
            hip=(h0[0], h1[0], h2[0], h3[0]),
            hip_rate=(h0[1], h1[1], h2[1], h3[1]),
            length=(n0[0] + m, n1[0] + m, n2[0] + m, n3[0] + m),
            length_rate=(n0[1], n1[1], n2[1], n3[1]),
            load=(f0, f1, f2, f3), contact=(f0 > 0.0, f1 > 0.0, f2 > 0.0, f3 > 0.0),
        )

    def actuate(self, hip_torque, knee_force, push: float = 0.0, pitch_torque: float = 0.0) -> None:
        """Joint torques and forces; ``push`` (N, forward) drives the base chain's x slider: a horizontal
        force on the body at the torso's pitch hinge (the torso's centre of mass, above the legs');
        ``pitch_torque`` (N m, nose-down positive) drives the pitch hinge: an external torque on the body."""
        pb.setJointMotorControlArray(self.robot, self.hips + self.knees, pb.TORQUE_CONTROL,
                                     forces=list(hip_torque) + list(knee_force), physicsClientId=self.client)
        if push:
            pb.setJointMotorControl2(self.robot, self.base[0], pb.TORQUE_CONTROL, force=push,
                                     physicsClientId=self.client)
        if pitch_torque:
            pb.setJointMotorControl2(self.robot, self.base[2], pb.TORQUE_CONTROL, force=pitch_torque,
                                     physicsClientId=self.client)

    def step(self) -> None:
        pb.stepSimulation(physicsClientId=self.client)

    def physics_settings(self) -> dict:
        """What PyBullet actually runs with (stored in every HDF5 file)."""
        eng = pb.getPhysicsEngineParameters(physicsClientId=self.client)
        ph = self.cfg.physics
        return {"engine": "pybullet", "fixed_time_step": eng["fixedTimeStep"],
                "num_solver_iterations": eng["numSolverIterations"], "num_sub_steps": eng["numSubSteps"],
                "gravity_z": eng["gravityAccelerationZ"], "ground_friction": ph.ground_friction,
                "foot_friction": ph.foot_friction, "contact_stiffness": ph.contact_stiffness,
                "contact_damping": ph.contact_damping, "friction_combination": "product (Bullet)",
                "planar_lock": "URDF base chain world->prismatic x->prismatic z->revolute pitch"}

    def close(self) -> None:
        if self.client is not None and pb.isConnected(self.client):
            pb.disconnect(self.client)
        self.client = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
