"""The leg controller: CPG + feedback + phase-switched PD, as a pure step function.

    control_step(state, sensors, params, dt) -> (state, command)

No PyBullet and no files here: the controller can be driven by fake sensor values
(see tests/test_controller.py), and a second physics engine needs no change to it.
Nothing here knows about gaits: every leg runs the same law with the same numbers.
"""
from __future__ import annotations

from operator import attrgetter
from typing import NamedTuple

from gaitsim.config import SHADOWED_KEY, EpisodeConfig
from gaitsim.cpg import CPGState, CPGWeights, cpg_step, initial_state


class Sensors(NamedTuple):
    """What the body reports each step. Per-leg tuples are in gaitsim.LEGS order."""

    x: float
    z: float
    pitch: float            # rad, positive nose-down
    vx: float
    pitch_rate: float
    hip: tuple              # rad, positive = leg forward, relative to the torso
    hip_rate: tuple
    length: tuple           # m, hip to foot centre
    length_rate: tuple
    load: tuple             # N, sum of foot-ground normal forces
    contact: tuple          # bool, foot touches the ground


class Command(NamedTuple):
    hip_torque: tuple       # N m
    knee_force: tuple       # N, positive extends the leg
    swing: tuple            # bool, from the CPG (flexor output > 0)


class ControllerState(NamedTuple):
    cpg: CPGState
    load_filtered: tuple


class ControlParams(NamedTuple):
    """Every number the control law uses, flat, at one speed."""

    weights: CPGWeights
    s: float
    tr: float
    k1: float
    k2: float
    theta0: float
    hip_vertical: bool      # hip feedback uses the leg angle from the vertical
    pd_vertical: bool       # hip PD servoes the leg angle from the vertical
    load_alpha: float       # low-pass factor per step (1 = raw load)
    sw_hip: float
    sw_hip_kp: float
    sw_hip_kd: float
    sw_len: float
    sw_len_kp: float
    sw_len_kd: float
    st_hip: float
    st_hip_kp: float
    st_hip_kd: float
    st_len: float
    st_len_kp: float
    st_len_kd: float
    st_push_only: bool = False   # stance knee force clipped at 0 (pd.stance_push_only)


# ControlParams field <- speed parameter (gaitsim.config.SPEED_PARAMETERS): the fields that vary with speed
SPEED_FIELDS = {"s": "s", "tr": "tr", "st_hip": "stance_hip_target", "st_hip_kp": "stance_hip_kp",
                "st_len_kp": "stance_length_kp", "sw_len": "swing_length_target", "sw_len_kp": "swing_length_kp"}


class SpeedPath:
    """The control parameters of one config as a function of the target speed, its fixed parts
    worked out once: an episode whose speed varies (the start-up blend, a ramp) asks at every physics
    step. The interpolation's arithmetic is the one the per-call version had, so the traces are the same bit for bit."""

    def __init__(self, cfg: EpisodeConfig):
        self.fixed = {k: attrgetter(key)(cfg) for k, key in SHADOWED_KEY.items()}  # the cpg/pd value of each
        pts = cfg.speed_map
        given = [(field, key) for field, key in SPEED_FIELDS.items() if pts and getattr(pts[0], key) is not None]
        self.keys = tuple(key for _, key in given)   # the speed parameters the speed_map gives
        self.base = _control_params(cfg, self.fixed)
        # where in ControlParams each given speed parameter goes, its value at each point, the map's segments
        self._slots = tuple(ControlParams._fields.index(field) for field, _ in given)
        self._values = [(p.speed, tuple(getattr(p, key) for key in self.keys)) for p in pts]
        self._segments = list(zip(self._values, self._values[1:]))

    def given_values(self, speed: float) -> tuple[float, ...]:
        """The speed parameters the speed_map gives (``keys``) at ``speed``: linear in speed between its
        points, held beyond its ends."""
        vals = self._values
        if speed <= vals[0][0]:
            return vals[0][1]
        for (v_lo, lo), (v_hi, hi) in self._segments:
            if speed <= v_hi:
                f = (speed - v_lo) / (v_hi - v_lo)
                return tuple([(1 - f) * a + f * b for a, b in zip(lo, hi)])
        return vals[-1][1]

    def parameters(self, speed: float) -> dict[str, float]:
        """The seven speed parameters at ``speed``: those the speed_map gives (``given_values``), the rest
        from the ``cpg`` and ``pd`` sections."""
        out = dict(self.fixed)
        if self._values:
            out.update(zip(self.keys, self.given_values(speed)))
        return out

    def __call__(self, speed: float) -> ControlParams:
        if not self._values:
            return self.base
        row = list(self.base)
        for slot, value in zip(self._slots, self.given_values(speed)):
            row[slot] = value
        return ControlParams._make(row)


def speed_parameters(cfg: EpisodeConfig, speed: float) -> dict[str, float]:
    """The seven speed parameters at ``speed`` (``SpeedPath.parameters``)."""
    return SpeedPath(cfg).parameters(speed)


def _control_params(cfg: EpisodeConfig, sp: dict[str, float]) -> ControlParams:
    c, fb, sw, st = cfg.cpg, cfg.feedback, cfg.pd.swing, cfg.pd.stance
    dt, tau = cfg.physics.timestep, fb.load_filter_tau
    return ControlParams(
        weights=CPGWeights(c.ta, c.beta, c.a, c.b, c.c), s=sp["s"], tr=sp["tr"],
        k1=fb.k1, k2=fb.k2, theta0=fb.theta0, hip_vertical=fb.hip_reference == "vertical",
        pd_vertical=cfg.pd.hip_reference == "vertical",
        load_alpha=1.0 if tau == 0 else dt / (tau + dt),
        sw_hip=sw.hip_target, sw_hip_kp=sw.hip_kp, sw_hip_kd=sw.hip_kd,
        sw_len=sp["swing_length_target"], sw_len_kp=sp["swing_length_kp"], sw_len_kd=sw.length_kd,
        st_hip=sp["stance_hip_target"], st_hip_kp=sp["stance_hip_kp"], st_hip_kd=st.hip_kd,
        st_len=st.length_target, st_len_kp=sp["stance_length_kp"], st_len_kd=st.length_kd,
        st_push_only=cfg.pd.stance_push_only,
    )


def control_params(cfg: EpisodeConfig, speed: float) -> ControlParams:
    return SpeedPath(cfg)(speed)


def initial_controller_state(cfg: EpisodeConfig) -> ControllerState:
    return ControllerState(initial_state(cfg.seed, cfg.cpg.init_noise), (0.0, 0.0, 0.0, 0.0))


def control_step(state: ControllerState, sen: Sensors, p: ControlParams, dt: float
                 ) -> tuple[ControllerState, Command]:
    """Feedback into the CPG, one CPG step, then PD by the new phase of each leg.

    Runs once per physics step, so it is written for speed (comprehensions over the legs, no
    per-leg appends); the arithmetic, term by term, is that of the plain per-leg loop
    (tests/test_controller.py keeps the two equal bit for bit)."""
    al = p.load_alpha
    f0, f1, f2, f3 = state.load_filtered
    l0, l1, l2, l3 = sen.load
    load = (f0 + al * (l0 - f0), f1 + al * (l1 - f1), f2 + al * (l2 - f2), f3 + al * (l3 - f3))
    k1, k2, theta0 = p.k1, p.k2, p.theta0
    if p.hip_vertical:   # leg angle from the vertical: hip joint angle minus the nose-down pitch
        pitch = sen.pitch
        feed_e = [k1 * (h - pitch - theta0) for h in sen.hip]
    else:
        feed_e = [k1 * (h - theta0) for h in sen.hip]
    feed_f = [-e - k2 * f for e, f in zip(feed_e, load)]   # eq. (1): negative load feedback to the flexor
    cpg = cpg_step(state.cpg, p.weights, p.s, p.tr, feed_e, feed_f, dt)
    hip, hip_rate = sen.hip, sen.hip_rate
    if p.pd_vertical:  # servo the leg angle from the vertical (hip joint angle minus the nose-down pitch)
        pitch, pitch_rate = sen.pitch, sen.pitch_rate
        hip = [h - pitch for h in hip]
        hip_rate = [r - pitch_rate for r in hip_rate]
    swing = tuple(u > 0.0 for u in cpg.uf)
    torques, forces = [], []
    for sw, h, hr, n, nr in zip(swing, hip, hip_rate, sen.length, sen.length_rate):
        if sw:
            torques.append(p.sw_hip_kp * (p.sw_hip - h) - p.sw_hip_kd * hr)
            forces.append(p.sw_len_kp * (p.sw_len - n) - p.sw_len_kd * nr)
        else:
            torques.append(p.st_hip_kp * (p.st_hip - h) - p.st_hip_kd * hr)
            f = p.st_len_kp * (p.st_len - n) - p.st_len_kd * nr
            forces.append(0.0 if f < 0.0 and p.st_push_only else f)
    return ControllerState(cpg, load), Command(tuple(torques), tuple(forces), swing)
