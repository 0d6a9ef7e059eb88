"""The same planar quadruped in MuJoCo: a second physics engine behind the interface of ``gaitsim.body.Body``.

Why: every result of gaitsim was made with Bullet's rigid contact. Running the same URDF, controller and
configs in another engine asks whether the gaits come from the model or from the engine (the paper used
Webots, i.e. ODE). Select it with ``physics.engine: mujoco`` (``pip install gaitsim[mujoco]``).

The URDF is compiled by MuJoCo's own URDF importer (the fixed ankle fuses each foot into its lower leg); a
ground plane is added. What differs from Bullet, and cannot be made equal (docs/modelling-choices.md,
physics engine):

- Contact is MuJoCo's soft constraint, never rigid: a critically damped one whose time constant is
  ``physics.mujoco_contact_timeconst`` (2 ms by default, four of the shipped 0.5 ms steps; MuJoCo's floor is
  two). Bullet's ``contact_stiffness`` (N/m) is refused: MuJoCo's direct form is a mass-normalised
  acceleration, so there is no honest translation.
- Friction: MuJoCo takes the larger of the two geoms' coefficients, Bullet their product. The ground's and
  the foot's coefficients are combined as Bullet does (product) and given to the foot; the ground gets 0.
- ``physics.solver_iterations`` sets MuJoCo's solver iterations (Newton solver, elliptic friction cones).
"""
from __future__ import annotations

import numpy as np

from gaitsim import LEGS
from gaitsim.body import EXPECTED_MASS, REQUIRED_JOINTS, check_joints, height_touching_ground, urdf_file
from gaitsim.config import ConfigError, EpisodeConfig
from gaitsim.controller import Sensors

MUJOCO_HINT = "pip install 'gaitsim[mujoco]' (or pip install mujoco)"


def _import_mujoco():
    try:
        import mujoco
    except ImportError:
        raise ConfigError(f"physics.engine: mujoco needs the mujoco package, which is not installed: {MUJOCO_HINT}") \
            from None
    return mujoco


class MujocoBody:
    """A planar quadruped in its own MuJoCo model and data; the methods of ``gaitsim.body.Body``."""

    def __init__(self, cfg: EpisodeConfig):
        mj = self.mj = _import_mujoco()
        self.cfg = cfg
        ph = cfg.physics
        source, path = urdf_file(cfg)
        try:
            spec = mj.MjSpec.from_string(path.read_text())
        except Exception as exc:  # MuJoCo's parser names the line
            raise ConfigError(f"{source}: {path}: MuJoCo cannot read it: {exc}") from None
        spec.option.timestep = ph.timestep
        spec.option.gravity = [0.0, 0.0, -ph.gravity]
        spec.option.iterations = ph.solver_iterations
        spec.option.cone = mj.mjtCone.mjCONE_ELLIPTIC
        spec.option.solver = mj.mjtSolver.mjSOL_NEWTON
        self.solref = [ph.mujoco_contact_timeconst, 1.0]   # time constant, critically damped
        self.friction = ph.ground_friction * ph.foot_friction   # Bullet's product (see the module's docstring)
        for g in spec.geoms:   # the robot collides with the ground only (Bullet: no self-collision either)
            g.contype, g.conaffinity = 2, 1
            g.solref = self.solref
            g.friction = [self.friction, 0.005, 0.0001]
        floor = spec.worldbody.add_geom(name="ground", type=mj.mjtGeom.mjGEOM_PLANE, size=[0, 0, 1])
        floor.contype, floor.conaffinity = 1, 2
        floor.solref = self.solref
        floor.friction = [0.0, 0.005, 0.0001]
        if ph.mujoco_friction_timeconst is not None:
            self._friction_pairs(spec, ph.mujoco_friction_timeconst)
        try:
            m = self.model = spec.compile()
        except Exception as exc:
            raise ConfigError(f"{source}: {path}: MuJoCo cannot compile it: {exc}") from None
        self.data = mj.MjData(m)
        jid = {mj.mj_id2name(m, mj.mjtObj.mjOBJ_JOINT, j): j for j in range(m.njnt)}
        # the same check as Body's: a revolute knee would run another mechanism without a word
        names = {mj.mjtJoint.mjJNT_HINGE: "revolute", mj.mjtJoint.mjJNT_SLIDE: "prismatic",
                 mj.mjtJoint.mjJNT_BALL: "spherical", mj.mjtJoint.mjJNT_FREE: "free"}
        check_joints(source, path, {n: names.get(m.jnt_type[j], str(m.jnt_type[j])) for n, j in jid.items()})
        self.knee_joint = jid["LF_knee"]   # one knee's joint limit settings, for physics_settings
        self.qpos = {n: int(m.jnt_qposadr[jid[n]]) for n in REQUIRED_JOINTS}
        self.dof = {n: int(m.jnt_dofadr[jid[n]]) for n in REQUIRED_JOINTS}
        self.hips = [f"{leg}_hip" for leg in LEGS]
        self.knees = [f"{leg}_knee" for leg in LEGS]
        # the foot geom of each leg: the sphere on the knee's child body
        self.foot_geom = {}
        for i, leg in enumerate(LEGS):
            body = m.jnt_bodyid[jid[f"{leg}_knee"]]
            spheres = [g for g in range(m.ngeom) if m.geom_bodyid[g] == body and m.geom_type[g] == mj.mjtGeom.mjGEOM_SPHERE]
            if len(spheres) != 1:
                raise ConfigError(f"{source}: {path}: leg {leg} has no single sphere foot below its knee")
            self.foot_geom[spheres[0]] = i
        self.ground = mj.mj_name2id(m, mj.mjtObj.mjOBJ_GEOM, "ground")
        dummies = {m.jnt_bodyid[jid["base_x"]], m.jnt_bodyid[jid["base_z"]]}
        mass = sum(m.body_mass[b] for b in range(1, m.nbody) if b not in dummies)
        if abs(mass - EXPECTED_MASS) > 0.01:
            raise ConfigError(f"{source}: {path}: total mass {mass:.4f} kg, expected {EXPECTED_MASS} kg (paper)")
        self._mass = float(mass)
        # hip-to-foot-centre length at knee slider 0, and the hips' places in the torso frame
        mj.mj_forward(m, self.data)
        hip_b = m.jnt_bodyid[jid["LF_hip"]]
        foot_b = m.geom_bodyid[next(iter(self.foot_geom))]
        foot_off = m.geom_pos[next(iter(self.foot_geom))]
        foot0 = self.data.xpos[foot_b] + self.data.xmat[foot_b].reshape(3, 3) @ foot_off
        self.min_leg_length = float(np.linalg.norm(self.data.xpos[hip_b] - foot0))
        self.foot_radius = float(m.geom_size[next(iter(self.foot_geom))][0])
        self.hip_pos = [tuple(m.body_pos[m.jnt_bodyid[jid[h]]]) for h in self.hips]   # in the torso frame
        self._force = np.zeros(6)

    def _friction_pairs(self, spec, timeconst: float) -> None:
        """Each foot touches the ground through an explicit contact pair whose friction directions have their own
        reference time constant (solreffriction), the normal keeping the contact's: a longer one weakens the lift
        MuJoCo's contact gives a foot that begins to slide (studies/mujoco_friction_ref.py)."""
        mj = self.mj
        for k, g in enumerate(g for g in spec.geoms if g.type == mj.mjtGeom.mjGEOM_SPHERE):   # the four feet
            g.name = g.name or f"foot{k}"
            g.contype = g.conaffinity = 0     # the pair is the foot's only contact
            pair = spec.add_pair()
            pair.geomname1, pair.geomname2 = g.name, "ground"
            pair.condim, pair.friction = 3, [self.friction, self.friction, 0.005, 0.0001, 0.0001]
            pair.solref, pair.solreffriction = self.solref, [timeconst, 1.0]

    # -- the interface of gaitsim.body.Body ------------------------------------------------
    def total_mass(self) -> float:
        return self._mass

    def reset(self, height: float, pitch: float, vx: float, hip: float, leg_length: float) -> None:
        d, q = self.data, self.qpos
        d.qpos[:] = 0.0
        d.qvel[:] = 0.0
        d.qpos[q["base_z"]], d.qpos[q["base_pitch"]] = height, pitch
        d.qvel[self.dof["base_x"]] = vx
        for h, k in zip(self.hips, self.knees):
            d.qpos[q[h]] = hip
            d.qpos[q[k]] = leg_length - self.min_leg_length
        self.mj.mj_forward(self.model, d)

    def kick_pitch_rate(self, delta: float) -> None:
        self.data.qvel[self.dof["base_pitch"]] += delta

    def standing_height(self, leg_length: float, leg_angle: float = 0.0, pitch: float = 0.0) -> float:
        return height_touching_ground(self.hip_pos, self.foot_radius, leg_length, leg_angle, pitch)

    def sense(self) -> Sensors:
        # plain lists and ints: indexing MjData's arrays or building one MjContact per contact costs
        # more than the physics step itself (29 against 9 us; this form: 14 us, the same values)
        d = self.data
        load = [0.0, 0.0, 0.0, 0.0]
        if d.ncon:
            con, feet, ground, force = d.contact, self.foot_geom, self.ground, self._force
            for i, (g1, g2) in enumerate(zip(con.geom1.tolist(), con.geom2.tolist())):
                leg = feet.get(g1 if g2 == ground else g2 if g1 == ground else -1)
                if leg is not None:
                    self.mj.mj_contactForce(self.model, d, i, force)
                    load[leg] += float(force[0])
        qp, qv = d.qpos.tolist(), d.qvel.tolist()
        q, v, m0 = self.qpos, self.dof, self.min_leg_length
        return Sensors(
            x=qp[q["base_x"]], z=qp[q["base_z"]], pitch=qp[q["base_pitch"]],
            vx=qv[v["base_x"]], pitch_rate=qv[v["base_pitch"]],
            hip=tuple(qp[q[h]] for h in self.hips), hip_rate=tuple(qv[v[h]] for h in self.hips),
            length=tuple(qp[q[k]] + m0 for k in self.knees), length_rate=tuple(qv[v[k]] for k in self.knees),
            load=tuple(load), contact=tuple(f > 0.0 for f in load),
        )

    def actuate(self, hip_torque, knee_force, push: float = 0.0, pitch_torque: float = 0.0) -> None:
        """As ``Body.actuate``: generalised forces on the joints, set anew every step."""
        f, v = self.data.qfrc_applied, self.dof
        for h, k, tau, force in zip(self.hips, self.knees, hip_torque, knee_force):
            f[v[h]], f[v[k]] = tau, force
        f[v["base_x"]], f[v["base_pitch"]] = push, pitch_torque

    def step(self) -> None:
        self.mj.mj_step(self.model, self.data)

    def physics_settings(self) -> dict:
        m, ph = self.model, self.cfg.physics
        return {"engine": "mujoco", "mujoco_version": self.mj.__version__, "fixed_time_step": float(m.opt.timestep),
                "num_solver_iterations": int(m.opt.iterations), "solver": "Newton", "cone": "elliptic",
                "integrator": "Euler (semi-implicit)", "gravity_z": float(m.opt.gravity[2]),
                "ground_friction": ph.ground_friction, "foot_friction": ph.foot_friction,
                "friction_combination": "product (as Bullet), given to the foot geom",
                "contact_solref": list(self.solref), "contact_timeconst": ph.mujoco_contact_timeconst,
                "friction_timeconst": ph.mujoco_friction_timeconst,   # None: the contact's
                # MuJoCo's defaults, kept: how the contact's impedance grows with penetration, and the
                # joint limits' own soft constraint (Bullet's limits are rigid)
                "contact_solimp": [float(v) for v in m.geom_solimp[next(iter(self.foot_geom))]],
                "joint_limit_solref": [float(v) for v in m.jnt_solref[self.knee_joint]],
                "planar_lock": "URDF base chain world->slide x->slide z->hinge pitch (MuJoCo URDF import)"}

    def close(self) -> None:
        self.model = self.data = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
