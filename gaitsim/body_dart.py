"""The same planar quadruped in DART: a third physics engine behind the interface of ``gaitsim.body.Body``.

Why: the paper ran in Webots, whose physics is ODE, and Bullet and MuJoCo disagree on one result (the
1.1 m/s trot flies in MuJoCo, not in Bullet: docs/reproduction.md, gap 7). DART is the engine nearest ODE
that pip can install: ODE's collision detector (``OdeCollisionDetector``), and DART's own constraint solver for
articulated bodies, which solves the step's contacts as one boxed LCP with the Dantzig pivoting routine ported from
ODE (falling back on projected Gauss-Seidel if Dantzig fails); rigid contact. Select it with
``physics.engine: dart`` (``pip install 'gaitsim[dart]'``).

What differs from Bullet, and cannot be made equal (docs/modelling-choices.md, physics engine):

- Contact is rigid, softened only by DART's fixed constraint-force mixing and error reduction, which dartpy
  does not expose; ``physics.contact_stiffness`` is refused. Webots's own default contact (softERP 0.2,
  softCFM 0.001) is softer; it cannot be set here.
- Friction: DART combines the two shapes' coefficients by its own rule; the ground's and the foot's are
  combined as Bullet does (product) and given to both shapes, which gives the product under either rule.
- The Dantzig solver is direct, so there are no solver iterations: ``physics.solver_iterations`` is unused
  and refused unless left at its default (DART's PGS fallback keeps its own).
- Its raw contact flickers: in the 1.08 m/s trot about half the stances have an air of a few milliseconds in them
  (Bullet's: 1%). The analysis fills airs under 80 ms (docs/analysis.md); the controller sees them in its load.
"""
from __future__ import annotations

import numpy as np

from gaitsim import LEGS
from gaitsim.body import EXPECTED_MASS, REQUIRED_JOINTS, check_joints, height_touching_ground, urdf_file
from gaitsim.config import ConfigError, EpisodeConfig
from gaitsim.controller import Sensors

DART_HINT = "pip install 'gaitsim[dart]' (or pip install dartpy)"


def _import_dart():
    try:
        import dartpy
    except ImportError:
        raise ConfigError(f"physics.engine: dart needs the dartpy package, which is not installed: {DART_HINT}") \
            from None
    return dartpy


def _ground(dart, friction: float):
    """The plane z = 0, unbounded (a box would end: a 2.7 m/s run covers 54 m in 20 s)."""
    ground = dart.dynamics.Skeleton("ground")
    _, body = ground.createWeldJointAndBodyNodePair()
    shape = body.createShapeNode(dart.dynamics.PlaneShape([0.0, 0.0, 1.0], 0.0))
    shape.createCollisionAspect()
    shape.createDynamicsAspect().setFrictionCoeff(friction)
    return ground


def _foot_body(knee):
    """The last body below a knee: DART keeps the fixed ankle, so the foot is a body of its own."""
    body = knee.getChildBodyNode()
    while body.getNumChildBodyNodes():
        body = body.getChildBodyNode(0)
    return body


class DartBody:
    """A planar quadruped in its own DART world; the methods of ``gaitsim.body.Body``."""

    def __init__(self, cfg: EpisodeConfig):
        dart = self.dart = _import_dart()
        self.cfg = cfg
        ph = cfg.physics
        source, path = urdf_file(cfg)
        sk = self.skeleton = dart.utils.DartLoader().parseSkeleton(str(path.resolve()))
        if sk is None:   # DART's parser has printed why on stderr
            raise ConfigError(f"{source}: {path}: DART cannot read it as a URDF")
        joints = {sk.getJoint(i).getName(): sk.getJoint(i) for i in range(sk.getNumJoints())}
        check_joints(source, path, {n: j.getType().removesuffix("Joint").lower() for n, j in joints.items()})
        self.hips = [f"{leg}_hip" for leg in LEGS]
        self.knees = [f"{leg}_knee" for leg in LEGS]
        for n in self.hips + self.knees:   # Bullet enforces the URDF's limits; DART only when asked
            joints[n].setLimitEnforcement(True)
        self.dof = {n: int(joints[n].getIndexInSkeleton(0)) for n in REQUIRED_JOINTS}
        self.friction = ph.ground_friction * ph.foot_friction   # Bullet's product (see the module's docstring)
        self.foot_shape = {}   # collision shape name -> leg index
        feet = [_foot_body(joints[f"{leg}_knee"]) for leg in LEGS]
        for i, (leg, foot) in enumerate(zip(LEGS, feet)):
            shapes = [foot.getShapeNode(k) for k in range(foot.getNumShapeNodes())
                      if foot.getShapeNode(k).getCollisionAspect() is not None]
            if len(shapes) != 1 or shapes[0].getShape().getType() != "SphereShape":
                raise ConfigError(f"{source}: {path}: leg {leg} has no single sphere foot below its knee")
            (shapes[0].getDynamicsAspect() or shapes[0].createDynamicsAspect()).setFrictionCoeff(self.friction)
            self.foot_shape[shapes[0].getName()] = i
            self.foot_radius = float(shapes[0].getShape().getRadius())
        dummies = {joints["base_x"].getChildBodyNode().getName(), joints["base_z"].getChildBodyNode().getName()}
        mass = sum(sk.getBodyNode(b).getMass() for b in range(sk.getNumBodyNodes())
                   if sk.getBodyNode(b).getName() not in dummies)
        if abs(mass - EXPECTED_MASS) > 0.01:
            raise ConfigError(f"{source}: {path}: total mass {mass:.4f} kg, expected {EXPECTED_MASS} kg (paper)")
        self._mass = float(mass)
        # hip-to-foot-centre length at knee slider 0, and the hips' places in the torso frame
        sk.setPositions(np.zeros(sk.getNumDofs()))
        hip = joints["LF_hip"].getChildBodyNode().getWorldTransform().translation()
        foot = feet[LEGS.index("LF")].getWorldTransform().translation()
        self.min_leg_length = float(np.linalg.norm(hip - foot))
        self.hip_pos = [tuple(float(v) for v in joints[h].getTransformFromParentBodyNode().translation())
                        for h in self.hips]

        world = self.world = dart.simulation.World()
        world.setTimeStep(ph.timestep)
        world.setGravity([0.0, 0.0, -ph.gravity])
        world.addSkeleton(sk)
        world.addSkeleton(_ground(dart, self.friction))
        solver = world.getConstraintSolver()
        solver.setCollisionDetector(dart.collision.OdeCollisionDetector())
        self._lcp = solver.getBoxedLcpSolver().getType()
        fallback = solver.getSecondaryBoxedLcpSolver()
        self._lcp_fallback = fallback.getType() if fallback is not None else None
        self._n = sk.getNumDofs()
        self._forces = np.zeros(self._n)
        self._index = [self.dof[n] for n in ("base_x", "base_z", "base_pitch")]
        self._hip_i = [self.dof[h] for h in self.hips]
        self._knee_i = [self.dof[k] for k in self.knees]

    # -- the interface of gaitsim.body.Body ------------------------------------------------
    def total_mass(self) -> float:
        return self._mass

    def reset(self, height: float, pitch: float, vx: float, hip: float, leg_length: float) -> None:
        q, v, d = np.zeros(self._n), np.zeros(self._n), self.dof
        q[d["base_z"]], q[d["base_pitch"]], v[d["base_x"]] = height, pitch, vx
        for h, k in zip(self.hips, self.knees):
            q[d[h]], q[d[k]] = hip, leg_length - self.min_leg_length
        self.skeleton.setPositions(q)
        self.skeleton.setVelocities(v)

    def kick_pitch_rate(self, delta: float) -> None:
        v = self.skeleton.getVelocities()
        v[self.dof["base_pitch"]] += delta
        self.skeleton.setVelocities(v)

    def standing_height(self, leg_length: float, leg_angle: float = 0.0, pitch: float = 0.0) -> float:
        return height_touching_ground(self.hip_pos, self.foot_radius, leg_length, leg_angle, pitch)

    def sense(self) -> Sensors:
        # the contacts of the last step, each with the constraint force the solver applied to its first
        # shape; F . n is the normal force whichever of the pair the foot is (n points at the first shape)
        load = [0.0, 0.0, 0.0, 0.0]
        feet = self.foot_shape
        for c in self.world.getLastCollisionResult().getContacts():
            leg = feet.get(c.collisionObject1.getShapeFrame().getName())
            if leg is None:
                leg = feet.get(c.collisionObject2.getShapeFrame().getName())
            if leg is not None:
                load[leg] += float(np.dot(c.force, c.normal))
        qp, qv = self.skeleton.getPositions().tolist(), self.skeleton.getVelocities().tolist()
        (ix, iz, ip), m0 = self._index, self.min_leg_length
        return Sensors(
            x=qp[ix], z=qp[iz], pitch=qp[ip], vx=qv[ix], pitch_rate=qv[ip],
            hip=tuple(qp[i] for i in self._hip_i), hip_rate=tuple(qv[i] for i in self._hip_i),
            length=tuple(qp[i] + m0 for i in self._knee_i), length_rate=tuple(qv[i] for i in self._knee_i),
            load=tuple(load), contact=tuple(f > 0.0 for f in load),
        )

    def actuate(self, hip_torque, knee_force, push: float = 0.0, pitch_torque: float = 0.0) -> None:
        """As ``Body.actuate``: generalised forces on the joints, set anew every step (DART clears them)."""
        f = self._forces
        f[:] = 0.0
        f[self._hip_i] = hip_torque
        f[self._knee_i] = knee_force
        f[self._index[0]], f[self._index[2]] = push, pitch_torque
        self.skeleton.setForces(f)

    def step(self) -> None:
        self.world.step()

    def physics_settings(self) -> dict:
        ph = self.cfg.physics
        return {"engine": "dart", "dartpy_version": self.dart.__version__,
                "fixed_time_step": float(self.world.getTimeStep()),
                "collision_detector": self.world.getConstraintSolver().getCollisionDetector().getType(),
                "lcp_solver": self._lcp, "lcp_fallback": self._lcp_fallback,
                "num_solver_iterations": "none (direct pivoting solver; the fallback's own if it is used)",
                "gravity_z": float(self.world.getGravity()[2]),
                "ground_friction": ph.ground_friction, "foot_friction": ph.foot_friction,
                "friction_combination": "product (as Bullet), given to the foot and the ground",
                "contact": "rigid; DART's own constraint-force mixing and error reduction (not settable)",
                "joint_limits": "enforced on hips and knees (as Bullet)",
                "planar_lock": "URDF base chain world->prismatic x->prismatic z->revolute pitch (DART URDF loader)"}

    def close(self) -> None:
        self.world = self.skeleton = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
