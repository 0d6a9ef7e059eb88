"""Does a sliding contact push the foot off the ground? One sphere in each engine (gap 7, session 25).

    python studies/sliding_contact.py      # a few seconds

Why: in the 1.08 m/s trot the rigid-contact engines (Bullet, DART with ODE's LCP routine) drag each foot forward
over its stance, 18-21 mm, until the CPG lifts it, and the trot has no flight; in MuJoCo the feet leave
16-28 ms early, hardly slide while in contact, and the trot flies, the more the stiffer its contact (docs/reproduction.md, section
6, gap 7). Coulomb friction with complementarity (the LCP) lets a sliding body stay on the ground; a convex,
soft-constraint model such as MuJoCo's need not. This isolates that one difference: a 1 kg sphere of the feet's
1 cm radius, planar (x and z only, no rolling), friction 1 against a plane, settled at rest for 1 s, then pulled
sideways by 1.5 m g (half of it left over friction) for 0.2 s, at the shipped 0.5 ms step. Printed: how far the
sphere's centre rose above its resting height, its largest upward speed, and how far it slid (98 mm if friction
holds it back by m g and it stays down).

Result (session 25): Bullet (rigid or soft) and DART keep it down, MuJoCo lifts it (0.2-5.3 mm). Weakened (its friction
directions' own reference, studies/mujoco_friction_ref.py), the lift falls 13-fold and MuJoCo's medium trot loses its
flight (docs/reproduction.md, section 2, a third engine).
"""
from __future__ import annotations

STEP, PULL, STEPS, SETTLE = 0.0005, 1.5 * 9.81, 400, 2000   # s, N (1.5 mu m g), 0.2 s, 1 s
RADIUS, MASS, MU = 0.01, 1.0, 1.0


def _row(engine: str, setting: str, z, vz, x, z0, x0) -> dict:
    return {"engine": engine, "setting": setting, "rise_mm": 1000 * (max(z) - z0),
            "up_speed_max": max(vz), "slid_mm": 1000 * (x[-1] - x0)}


def mujoco_pull(xml: str) -> tuple[list, list, list, float, float]:
    """A MuJoCo model of the sphere (x and z slides), settled and then pulled: z, z speed and x per step, and the
    resting z and x."""
    import mujoco
    m = mujoco.MjModel.from_xml_string(xml)
    d = mujoco.MjData(m)
    for _ in range(SETTLE):
        mujoco.mj_step(m, d)
    z0, x0, z, vz, x = d.qpos[1], d.qpos[0], [], [], []
    for _ in range(STEPS):
        d.qfrc_applied[0] = PULL
        mujoco.mj_step(m, d)
        z.append(d.qpos[1]), vz.append(d.qvel[1]), x.append(d.qpos[0])
    return z, vz, x, z0, x0


def mujoco_sphere(timeconst: float, cone: str = "elliptic", extra: str = "") -> dict:
    contact = f'solref="{timeconst} 1"'
    xml = (f'<mujoco><option timestep="{STEP}" cone="{cone}" solver="Newton" iterations="50" {extra}/><worldbody>'
           f'<geom type="plane" size="0 0 1" friction="0 0.005 0.0001" {contact}/>'
           f'<body pos="0 0 {RADIUS}"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 0 1"/>'
           f'<geom type="sphere" size="{RADIUS}" mass="{MASS}" friction="{MU} 0.005 0.0001" {contact}/></body>'
           '</worldbody></mujoco>')
    return _row("MuJoCo", f"{timeconst * 1000:g} ms, {cone}{', ' + extra if extra else ''}", *mujoco_pull(xml))


def bullet_sphere(stiffness: float | None = None, damping: float | None = None) -> dict:
    import pybullet as pb
    c = pb.connect(pb.DIRECT)
    try:
        pb.setGravity(0, 0, -9.81, physicsClientId=c)
        pb.setPhysicsEngineParameter(fixedTimeStep=STEP, numSolverIterations=50, physicsClientId=c)
        ground = pb.createMultiBody(0, pb.createCollisionShape(pb.GEOM_PLANE, physicsClientId=c), physicsClientId=c)
        ball = pb.createMultiBody(MASS, pb.createCollisionShape(pb.GEOM_SPHERE, radius=RADIUS, physicsClientId=c),
                                  basePosition=[0, 0, RADIUS], physicsClientId=c)
        soft = {} if stiffness is None else {"contactStiffness": stiffness, "contactDamping": damping}
        # a huge rotational inertia: the sphere slides and does not roll, as the planar feet of the model
        pb.changeDynamics(ball, -1, lateralFriction=MU, localInertiaDiagonal=[1e6] * 3, linearDamping=0,
                          angularDamping=0, **soft, physicsClientId=c)
        pb.changeDynamics(ground, -1, lateralFriction=1.0, physicsClientId=c)
        for _ in range(SETTLE):
            pb.stepSimulation(physicsClientId=c)
        p0 = pb.getBasePositionAndOrientation(ball, physicsClientId=c)[0]
        z, vz, x = [], [], []
        for _ in range(STEPS):
            pos = pb.getBasePositionAndOrientation(ball, physicsClientId=c)[0]
            pb.applyExternalForce(ball, -1, [PULL, 0, 0], pos, pb.WORLD_FRAME, physicsClientId=c)
            pb.stepSimulation(physicsClientId=c)
            pos = pb.getBasePositionAndOrientation(ball, physicsClientId=c)[0]
            z.append(pos[2]), vz.append(pb.getBaseVelocity(ball, physicsClientId=c)[0][2]), x.append(pos[0])
    finally:
        pb.disconnect(c)
    setting = "rigid" if stiffness is None else f"soft {stiffness:g} N/m, {damping:g} N s/m"
    return _row("Bullet", setting, z, vz, x, p0[2], p0[0])


def dart_sphere() -> dict:
    import dartpy as dart
    world = dart.simulation.World()
    world.setTimeStep(STEP)
    world.setGravity([0.0, 0.0, -9.81])
    ball = dart.dynamics.Skeleton("ball")
    jx, bx = ball.createPrismaticJointAndBodyNodePair()
    jx.setAxis([1.0, 0.0, 0.0])
    jz, bz = ball.createPrismaticJointAndBodyNodePair(bx)
    jz.setAxis([0.0, 0.0, 1.0])
    bx.setMass(1e-4)
    bz.setMass(MASS)
    shape = bz.createShapeNode(dart.dynamics.SphereShape(RADIUS))
    shape.createCollisionAspect()
    shape.createDynamicsAspect().setFrictionCoeff(MU)
    ball.setPositions([0.0, RADIUS])
    world.addSkeleton(ball)
    ground = dart.dynamics.Skeleton("ground")
    _, gb = ground.createWeldJointAndBodyNodePair()
    plane = gb.createShapeNode(dart.dynamics.PlaneShape([0.0, 0.0, 1.0], 0.0))
    plane.createCollisionAspect()
    plane.createDynamicsAspect().setFrictionCoeff(MU)
    world.addSkeleton(ground)
    world.getConstraintSolver().setCollisionDetector(dart.collision.OdeCollisionDetector())
    for _ in range(SETTLE):
        world.step()
    (x0, z0), z, vz, x = ball.getPositions(), [], [], []
    for _ in range(STEPS):
        ball.setForces([PULL, 0.0])
        world.step()
        q, v = ball.getPositions(), ball.getVelocities()
        z.append(q[1]), vz.append(v[1]), x.append(q[0])
    return _row("DART (ODE's LCP)", "rigid", z, vz, x, z0, x0)


def rows() -> list[dict]:
    out = [mujoco_sphere(tc) for tc in (0.001, 0.002, 0.004, 0.008)]
    out += [mujoco_sphere(0.002, "pyramidal"), mujoco_sphere(0.002, extra='impratio="10"'),
            mujoco_sphere(0.002, extra='noslip_iterations="20"')]
    out += [bullet_sphere(), bullet_sphere(3e4, 300.0), dart_sphere()]
    return out


if __name__ == "__main__":
    import pandas as pd
    print(pd.DataFrame(rows()).to_string(index=False, float_format=lambda v: f"{v:.3f}"))
    print("(0.2 s at a net 0.5 g: 98 mm slid, with friction m g the whole time)")
