"""Episode configuration: the schema, YAML loading, ``--set`` overrides and clear errors.

Every key is documented in ``docs/config.md``. Units are SI; angles are radians.
A config is *resolved* once (defaults filled, paths made absolute, overrides applied) and
that resolved form is what an HDF5 file stores, so an episode can be rerun from its file.
"""
from __future__ import annotations

import copy
import dataclasses
import difflib
from pathlib import Path
from typing import Any, Literal, Optional, Union, get_args

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, create_model, model_validator

# libyaml's emitter writes the text PyYAML's pure-Python one does (checked on all 5,543 episodes of the
# shipped configs and studies; tests/test_sweep.py holds it to it on paper.yaml) about 4x faster: a sweep dumps every
# episode's config to name its file (gaitsim.sweep.config_hash). PyYAML built without libyaml falls back.
YAML_DUMPER = getattr(yaml, "CSafeDumper", yaml.SafeDumper)


class ConfigError(ValueError):
    """A config that cannot be used; the message names the file, the key and what was expected."""


class KeyProblem(ValueError):
    """A cross-field check that failed, pinned to one ``key`` of the model it was raised in."""

    def __init__(self, key: str, message: str):
        super().__init__(message)
        self.key = key


class _Strict(BaseModel):
    # NaN and infinity are never meaningful config values (they only make the physics diverge).
    model_config = ConfigDict(extra="forbid", validate_assignment=True, allow_inf_nan=False)




class PhasePD(_Strict):
    """PD targets and gains for one phase (swing or stance) of a leg."""

    hip_target: float = Field(description="hip angle target, rad (positive = leg forward)")
    hip_kp: float = Field(ge=0, description="hip stiffness, N m/rad")
    hip_kd: float = Field(ge=0, description="hip damping, N m s/rad")
    length_target: float = Field(gt=0, description="hip-to-foot leg length target, m")
    length_kp: float = Field(ge=0, description="leg spring stiffness, N/m")
    length_kd: float = Field(ge=0, description="leg damping, N s/m")


class PDConfig(_Strict):
    swing: PhasePD = PhasePD(hip_target=1.312, hip_kp=7.6, hip_kd=1.0,
                             length_target=0.117, length_kp=1860.0, length_kd=40.0)
    stance: PhasePD = PhasePD(hip_target=-0.438, hip_kp=8.13, hip_kd=1.0,
                              length_target=0.190, length_kp=1970.0, length_kd=40.0)
    hip_reference: Literal["torso", "vertical"] = Field(
        "torso", description="hip angle the hip PD servoes: joint angle (torso) or leg angle from the vertical")
    stance_push_only: bool = Field(
        False, description="clip the stance knee force at 0 N: the stance leg a compression spring that pushes "
                           "and never pulls (the paper's 'passive compression spring'); a probe, off in the model")


class CPGConfig(_Strict):
    """Matsuoka half-centre oscillators, one per leg (model-notes.md values)."""

    tr: float = Field(0.0473, gt=0, description="rise time constant of u, s")
    ta: float = Field(0.6, gt=0, description="adaptation time constant of v, s")
    s: float = Field(1.71, description="tonic input")
    beta: float = Field(3.0, ge=0, description="self-inhibition (adaptation) gain")
    a: float = Field(-0.3, le=0, description="contralateral weight (LF-RF, LH-RH); the recovered value, configs/model.yaml ships -0.4")
    b: float = Field(-0.8, le=0, description="ipsilateral weight (LF-LH, RF-RH)")
    c: float = Field(-2.0, le=0, description="extensor-flexor mutual inhibition weight")
    init_noise: float = Field(0.5, ge=0, description="amplitude of the seeded random initial state")


class FeedbackConfig(_Strict):
    k1: float = Field(3.0, ge=0, description="hip-angle feedback gain, 1/rad")
    k2: float = Field(0.0, ge=0, description="leg-loading feedback gain, 1/N")
    theta0: float = Field(-0.262, description="hip reference angle of the hip feedback, rad")
    hip_reference: Literal["torso", "vertical"] = Field("torso", description="hip angle fed back: joint angle (torso) or leg angle from the vertical")
    load_filter_tau: float = Field(0.0, ge=0, description="first-order low-pass of the foot load, s (0 = raw)")
    load_noise: float = Field(0.0, ge=0, description="standard deviation of zero-mean Gaussian noise added to each "
                              "foot's load before the feedback (a tactile sensor's noise), N; drawn from the seed "
                              "(gaitsim.sensor_noise); 0 = the exact contact force")
    load_noise_tau: float = Field(0.01, ge=0, description="correlation time of that noise (Ornstein-Uhlenbeck), s "
                                  "(0 = white at the physics step)")


class SpeedPoint(_Strict):
    """The speed parameters at one target speed; between points they are linearly interpolated.

    A point gives only the parameters that vary with speed; the others keep the values of the
    ``cpg`` and ``pd`` sections at every speed. Every point must give the same parameters.
    A parameter given here shadows its ``cpg``/``pd`` key (e.g. ``pd.stance.hip_kp``); an override
    of a shadowed key would change nothing and is refused (``config_from_dict``).
    """

    speed: float = Field(gt=0, description="target forward speed, m/s")
    s: Optional[float] = Field(None, description="tonic input (shadows cpg.s)")
    tr: Optional[float] = Field(None, gt=0, description="rise time constant, s (shadows cpg.tr)")
    stance_hip_target: Optional[float] = Field(None, description="rad (shadows pd.stance.hip_target)")
    stance_hip_kp: Optional[float] = Field(None, ge=0, description="N m/rad (shadows pd.stance.hip_kp)")
    stance_length_kp: Optional[float] = Field(None, ge=0, description="N/m (shadows pd.stance.length_kp)")
    swing_length_target: Optional[float] = Field(None, gt=0, description="m (shadows pd.swing.length_target)")
    swing_length_kp: Optional[float] = Field(None, ge=0, description="N/m (shadows pd.swing.length_kp)")

    def given(self) -> tuple[str, ...]:
        return tuple(k for k in SPEED_PARAMETERS if getattr(self, k) is not None)


SPEED_PARAMETERS = ("s", "tr", "stance_hip_target", "stance_hip_kp", "stance_length_kp",
                    "swing_length_target", "swing_length_kp")
# the cpg/pd key each speed parameter shadows when a speed_map gives it
SHADOWED_KEY = {"s": "cpg.s", "tr": "cpg.tr", "stance_hip_target": "pd.stance.hip_target",
                "stance_hip_kp": "pd.stance.hip_kp", "stance_length_kp": "pd.stance.length_kp",
                "swing_length_target": "pd.swing.length_target", "swing_length_kp": "pd.swing.length_kp"}


class SpeedRamp(_Strict):
    """Speed parameters moved smoothly in time: hold ``start`` for ``hold`` s, ramp at ``accel``."""

    start: float = Field(gt=0)
    end: float = Field(gt=0)
    accel: float = Field(gt=0, description="magnitude of the ramp, m/s^2 (sign from start/end)")
    hold: float = Field(0.0, ge=0, description="time at the start speed before the ramp, s")

    def at(self, t: float) -> float:
        if t <= self.hold:
            return self.start
        step = self.accel * (t - self.hold)
        if self.end >= self.start:
            return min(self.end, self.start + step)
        return max(self.end, self.start - step)

    @property
    def lo(self) -> float:
        return min(self.start, self.end)

    @property
    def hi(self) -> float:
        return max(self.start, self.end)


class PhysicsConfig(_Strict):
    engine: Literal["pybullet", "mujoco", "dart"] = Field(
        "pybullet", description="physics engine: pybullet (every documented result), mujoco (a second engine, "
                                "gaitsim.body_mujoco; pip install 'gaitsim[mujoco]') or dart (a third, ODE's "
                                "collision and LCP solver, gaitsim.body_dart; pip install 'gaitsim[dart]')")
    timestep: float = Field(0.001, gt=0, le=0.01, description="physics step, s")
    solver_iterations: int = Field(50, ge=1, le=1000, description="pybullet and mujoco: the contact solver's "
                                                                  "iterations; dart's solver is direct (left at 50)")
    gravity: float = Field(9.81, gt=0)
    ground_friction: float = Field(1.0, ge=0)
    foot_friction: float = Field(1.0, ge=0)
    contact_stiffness: Optional[float] = Field(None, gt=0, description="pybullet only: foot contact stiffness, N/m "
                                                                               "(None = rigid)")
    contact_damping: Optional[float] = Field(None, gt=0, description="pybullet only: foot contact damping, N s/m")
    record_rate: float = Field(500.0, ge=200, description="trace sampling rate, Hz")
    mujoco_contact_timeconst: float = Field(
        0.002, gt=0, description="mujoco only: the foot contact's time constant, s (MuJoCo's solref, critically "
                                 "damped; at least 2 time steps); refused with pybullet")
    mujoco_friction_timeconst: Optional[float] = Field(
        None, gt=0, description="mujoco only: a time constant of the feet's friction directions of their own, s "
                                "(MuJoCo's solreffriction on explicit foot-ground pairs; None = the contact's); a "
                                "longer one weakens MuJoCo's lifting of sliding feet (docs/reproduction.md, gap 7)")

    @model_validator(mode="after")
    def _soft_contact_pair(self):
        if (self.contact_stiffness is None) != (self.contact_damping is None):
            raise KeyProblem("contact_damping" if self.contact_damping is None else "contact_stiffness",
                             "contact_stiffness and contact_damping must be given together")
        if self.engine == "mujoco" and self.contact_stiffness is not None:
            # MuJoCo's direct solref form is a mass-normalised acceleration, not N/m: no honest translation
            raise KeyProblem("contact_stiffness", "is a Bullet setting (N/m); with engine: mujoco set "
                                                  "mujoco_contact_timeconst instead")
        if self.engine == "dart" and self.contact_stiffness is not None:
            raise KeyProblem("contact_stiffness", "is a Bullet setting (N/m); engine: dart has rigid contact only "
                                                  "(dartpy does not expose its softness)")
        default_iterations = type(self).model_fields["solver_iterations"].default
        if self.engine == "dart" and self.solver_iterations != default_iterations:
            raise KeyProblem("solver_iterations", "engine: dart solves contact by a direct (Dantzig) LCP solver, "
                                                  f"without iterations: leave it at {default_iterations}")
        default_timeconst = type(self).model_fields["mujoco_contact_timeconst"].default
        if self.engine != "mujoco" and self.mujoco_contact_timeconst != default_timeconst:
            # a setting the engine would not use is refused, not ignored (as contact_stiffness with mujoco);
            # by value: the resolved config carries every default, so "was it given" is not known here
            other = ("; dart's contact is rigid only" if self.engine == "dart"
                     else ", or contact_stiffness/contact_damping for a soft Bullet contact")
            raise KeyProblem("mujoco_contact_timeconst", f"is a MuJoCo setting; engine is {self.engine}: set "
                                                         f"engine: mujoco{other}")
        if self.engine != "mujoco" and self.mujoco_friction_timeconst is not None:
            raise KeyProblem("mujoco_friction_timeconst", f"is a MuJoCo setting; engine is {self.engine}")
        if (self.engine == "mujoco" and self.mujoco_friction_timeconst is not None
                and self.mujoco_friction_timeconst < 2 * self.timestep):
            raise KeyProblem("mujoco_friction_timeconst", f"{self.mujoco_friction_timeconst:g} s is under two time "
                                                          f"steps ({2 * self.timestep:g} s)")
        if self.engine == "mujoco" and self.mujoco_contact_timeconst < 2 * self.timestep:
            raise KeyProblem("mujoco_contact_timeconst", f"{self.mujoco_contact_timeconst:g} s is under two time "
                                                         f"steps ({2 * self.timestep:g} s), where MuJoCo would "
                                                         "silently raise it")
        return self


def _unit(name: str) -> str:
    return "kg" if name.endswith("_mass") else "rad" if name == "hip_limit" else "m"


def _geometry_config() -> type[BaseModel]:
    """One optional key per ``gaitsim.model.Geometry`` field: the body built from these changes."""
    from gaitsim.model import Geometry
    signed = {"com_x", "hip_z"}   # offsets may be negative; every other field is a size or a mass
    return create_model("GeometryConfig", __base__=_Strict, **{
        f.name: (Optional[float], Field(None, **({} if f.name in signed else {"gt": 0}),
                                       description=f"gaitsim.model.Geometry.{f.name}, {_unit(f.name)} (default "
                                                   f"{f.default:g}; urdf/quadruped/README.md); any key set here "
                                                   "builds the body from Geometry instead of a URDF file"))
        for f in dataclasses.fields(Geometry)})


GeometryConfig = _geometry_config()


class ModelConfig(_Strict):
    urdf: Optional[str] = Field(None, description="URDF path (relative to the config file); None = bundled "
                                                  "(or generated, when a model.geometry key is set)")
    geometry: GeometryConfig = Field(GeometryConfig(), description="a variant body: Geometry fields to change")

    @model_validator(mode="after")
    def _one_body(self):
        if self.urdf and self.geometry_changes():
            raise KeyProblem("geometry", "give either model.urdf or model.geometry, not both "
                                         f"(model.urdf is {self.urdf})")
        return self

    def geometry_changes(self) -> dict[str, float]:
        """The ``Geometry`` fields this config changes (m, kg, rad); empty = the URDF file is used."""
        return self.geometry.model_dump(exclude_none=True)


class InitialConfig(_Strict):
    height: Optional[float] = Field(None, gt=0, description="torso height at t=0, m (None = standing on stance legs)")
    vx: Optional[float] = Field(0.0, description="forward speed at t=0, m/s (None = the target speed at t=0)")
    startup: float = Field(0.0, ge=0, description="the target speed moves linearly from the slowest "
                                                 "speed_map point's to the episode's over this time (the speed "
                                                 "parameters follow it along the map), s")
    pitch: float = Field(0.0, description="torso pitch at t=0, rad (positive nose-down)")
    hip: float = Field(0.0, description="every leg's angle from the vertical at t=0, rad (positive forward); "
                                        "the lowest foot touches the ground")


class PerturbationConfig(_Strict):
    """Probes of the body: one kick of the whole body's pitch rate (stability, docs/reproduction.md,
    gap 1), a steady horizontal push (the load shift of an acceleration without one, gap 5) and an
    external pitch damper (slowing the body's turning, gap 6). The push and the
    damper act over the same window, [push_from, push_until)."""

    time: Optional[float] = Field(None, ge=0, description="when the pitch rate is kicked, s (None = never)")
    pitch_rate: float = Field(0.0, description="added to the body's pitch rate at `time`, rad/s (positive nose-down)")
    push: float = Field(0.0, description="steady horizontal force on the body at the torso's pitch hinge (its "
                                         "centre of mass), N, positive forward; from `push_from` on")
    push_from: float = Field(0.0, ge=0, description="when the push starts, s")
    push_until: Optional[float] = Field(None, ge=0, description="when the push ends, s (None = at the end)")
    pitch_damping: float = Field(0.0, ge=0, description="external torque on the body's pitch hinge against its "
                                 "pitch rate, N m s/rad (torque = -pitch_damping x pitch rate); over the push's "
                                 "window")

    def _inside(self, t: float) -> bool:
        return self.push_from <= t and (self.push_until is None or t < self.push_until)

    def push_at(self, t: float) -> float:
        """The push acting at time t, N (0 outside [push_from, push_until))."""
        return self.push if self._inside(t) else 0.0

    def pitch_torque_at(self, t: float, pitch_rate: float) -> float:
        """The damper's torque on the pitch hinge at time t, N m (+ nose-down; 0 outside the window)."""
        return -self.pitch_damping * pitch_rate if self.pitch_damping and self._inside(t) else 0.0

    @model_validator(mode="after")
    def _push_window(self):
        if self.push_until is not None and self.push_until <= self.push_from:
            raise KeyProblem("push_until", f"expected a time after perturbation.push_from ({self.push_from:g} s), "
                                           f"got {self.push_until:g} s: the push would never act")
        return self


class TerminationConfig(_Strict):
    min_height: float = Field(0.03, description="episode ends as 'fell' when the torso centre is lower, m")
    max_pitch: float = Field(0.8, gt=0, description="episode ends as 'fell' beyond this |pitch|, rad")


class AnalysisConfig(_Strict):
    warmup: float = Field(5.0, ge=0, description="time discarded before classification, s")
    level_threshold: float = Field(0.05, gt=0, lt=0.5, description="|lag| below this is 'level' (fraction of stride)")
    tilt_threshold: float = Field(0.005, gt=0, description="|pitch| over a pair's stance above this is tilted, rad")
    late_stance: float = Field(1.0, gt=0, le=1, description="latter fraction of a pair's common stance used for tilt")
    steady_strides: int = Field(10, ge=1, description="strides of one gait that make it steady")


class EpisodeConfig(_Strict):
    """One episode. ``speed`` selects the speed parameters from ``speed_map``."""

    name: str = Field("episode", description="label stored in the HDF5 file")
    speed: Union[float, SpeedRamp] = Field(1.1, description="target speed selecting the speed parameters, m/s, or a ramp {start, end, accel, hold}")
    duration: float = Field(20.0, gt=0, le=3600, description="simulated time, s")
    seed: int = Field(0, ge=0, description="sets the initial CPG state (nothing else)")
    speed_map: list[SpeedPoint] = Field(default_factory=list, description="speed parameters by target speed, interpolated linearly (empty = the cpg/pd values at every speed)")
    cpg: CPGConfig = CPGConfig()
    feedback: FeedbackConfig = FeedbackConfig()
    pd: PDConfig = PDConfig()
    physics: PhysicsConfig = PhysicsConfig()
    model: ModelConfig = ModelConfig()
    initial: InitialConfig = InitialConfig()
    perturbation: PerturbationConfig = PerturbationConfig()
    termination: TerminationConfig = TerminationConfig()
    analysis: AnalysisConfig = AnalysisConfig()

    @model_validator(mode="after")
    def _speed_covered(self):
        if isinstance(self.speed, (int, float)) and self.speed <= 0:
            raise KeyProblem("speed", f"expected a speed > 0 m/s, got {self.speed!r}")
        if not self.speed_map:
            return self
        speeds = [p.speed for p in self.speed_map]
        if speeds != sorted(speeds) or len(set(speeds)) != len(speeds):
            raise KeyProblem("speed_map", f"the speeds must be strictly increasing, got {speeds}")
        given = sorted({p.given() for p in self.speed_map})
        if len(given) > 1:
            raise KeyProblem("speed_map", f"every point must give the same speed parameters, got {given}")
        lo_hi = (self.speed.lo, self.speed.hi) if isinstance(self.speed, SpeedRamp) else (self.speed, self.speed)
        if lo_hi[0] < speeds[0] - 1e-9 or lo_hi[1] > speeds[-1] + 1e-9:
            shown = f"{lo_hi[0]:g}" if lo_hi[0] == lo_hi[1] else f"{lo_hi[0]:g}..{lo_hi[1]:g}"
            raise KeyProblem("speed", f"expected a speed within the speed_map range {speeds[0]:g}..{speeds[-1]:g} "
                                      f"m/s, got {shown} m/s")
        return self

    def speed_at(self, t: float) -> float:
        """Target speed at time t: the ramp (or constant), blended in from the slowest point during startup."""
        v = self.speed.at(t) if isinstance(self.speed, SpeedRamp) else float(self.speed)
        T = self.initial.startup
        if T > 0 and t < T and self.speed_map:
            v0 = self.speed_map[0].speed
            v = v0 + (v - v0) * t / T
        return v

    @property
    def speed_varies(self) -> bool:
        return isinstance(self.speed, SpeedRamp) or (self.initial.startup > 0 and bool(self.speed_map))

    def urdf_path(self) -> Path:
        """The URDF the episode loads: ``model.urdf``, a file generated from ``model.geometry``
        (gaitsim.model.generated_urdf), or the bundled model."""
        from gaitsim.model import Geometry, bundled_urdf, generated_urdf
        changes = self.model.geometry_changes()
        if changes:
            return generated_urdf(Geometry(**changes))
        return Path(self.model.urdf) if self.model.urdf else bundled_urdf()

    def to_yaml(self) -> str:
        return yaml.dump(self.model_dump(mode="json"), Dumper=YAML_DUMPER, sort_keys=False)


# --------------------------------------------------------------------------------------------
# Loading, overrides and messages

def valid_keys(model: type[BaseModel] = EpisodeConfig, prefix: str = "") -> list[str]:
    """Every dotted key the schema accepts (for 'did you mean' suggestions)."""
    keys = []
    for name, field in model.model_fields.items():
        dotted = prefix + name
        keys.append(dotted)
        ann = field.annotation
        if isinstance(ann, type) and issubclass(ann, BaseModel):
            keys.extend(valid_keys(ann, dotted + "."))
    keys += [f"speed.{k}" for k in SpeedRamp.model_fields] if not prefix else []
    return keys


def _suggestion_keys() -> list[str]:
    """valid_keys() plus the keys of a speed_map entry, its index written '#'."""
    return valid_keys() + [f"speed_map.#.{k}" for k in SpeedPoint.model_fields]


def suggest(key: str) -> str:
    """' (did you mean 'feedback.k2'?)' for a mistyped dotted key, or '' when nothing is close.

    Keys in the same section are preferred; a bare leaf that exists in one or two sections
    (``k2`` -> ``feedback.k2``) is suggested with its section.
    """
    parts = str(key).split(".")
    indices = [p for p in parts if p.isdigit()]
    norm = ".".join("#" if p.isdigit() else p for p in parts)
    cands = _suggestion_keys()
    parent = norm.rpartition(".")[0]
    same = [c for c in cands if c.rpartition(".")[0] == parent]
    close = (difflib.get_close_matches(norm, same, n=1, cutoff=0.6)
             or difflib.get_close_matches(norm, cands, n=1, cutoff=0.6))
    if not close:
        close = [c for c in cands if "#" not in c and c.rpartition(".")[2] == parts[-1] and c != norm][:2]
    if not close:
        return ""

    def fill(c: str) -> str:
        it = iter(indices)
        return ".".join(next(it, "0") if p == "#" else p for p in c.split("."))

    return " (did you mean " + " or ".join(f"'{fill(c)}'" for c in close) + "?)"


def _line_of(node: yaml.Node | None, path: tuple) -> int | None:
    """1-based line of the YAML node at ``path`` (mapping keys / sequence indices), if any."""
    line = None
    for part in path:
        if isinstance(node, yaml.MappingNode):
            for k, v in node.value:
                if k.value == str(part):
                    line, node = k.start_mark.line + 1, v
                    break
            else:
                return line
        elif isinstance(node, yaml.SequenceNode) and isinstance(part, int) and part < len(node.value):
            node = node.value[part]
            line = node.start_mark.line + 1
        else:
            return line
    return line


def _model_of(annotation) -> type[BaseModel] | None:
    """The pydantic model inside an annotation (``X``, ``Optional[X]``, ``list[X]``, ``Union[float, X]``)."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return annotation
    for arg in get_args(annotation):
        m = _model_of(arg)
        if m is not None:
            return m
    return None


def _description(loc: tuple) -> str:
    """The schema's description (meaning and unit) of the field at ``loc``, or ''."""
    model, field = EpisodeConfig, None
    for part in loc:
        if isinstance(part, int):
            continue
        if model is None or part not in model.model_fields:
            return ""
        field = model.model_fields[part]
        model = _model_of(field.annotation)
    return (field.description or "") if field is not None else ""


def _num(v) -> str:
    return f"{v:g}" if isinstance(v, (int, float)) and not isinstance(v, bool) else str(v)


_EXPECTED = {
    "greater_than": "expected a value > {gt}",
    "greater_than_equal": "expected a value >= {ge}",
    "less_than": "expected a value < {lt}",
    "less_than_equal": "expected a value <= {le}",
    "float_type": "expected a number", "float_parsing": "expected a number",
    "finite_number": "expected a finite number",
    "int_type": "expected a whole number", "int_parsing": "expected a whole number",
    "int_from_float": "expected a whole number",
    "bool_type": "expected true or false", "bool_parsing": "expected true or false",
    "string_type": "expected a text string",
    "literal_error": "expected one of {expected}",
    "model_type": "expected a mapping of keys", "dict_type": "expected a mapping of keys",
    "model_attributes_type": "expected a mapping of keys",
    "list_type": "expected a list",
}

SPEED_EXPECTED = "expected a number (m/s) or a mapping {start, end, accel}"
MAX_LINES = 6


def _has_path(node: yaml.Node | None, path: tuple) -> bool:
    """Whether the whole ``path`` (mapping keys / sequence indices) is in this YAML tree."""
    for part in path:
        if isinstance(node, yaml.MappingNode):
            node = next((v for k, v in node.value if k.value == str(part)), None)
            if node is None:
                return False
        elif isinstance(node, yaml.SequenceNode) and isinstance(part, int) and part < len(node.value):
            node = node.value[part]
        else:
            return False
    return True


def _format_validation(err: ValidationError, source: str, root: yaml.Node | None,
                       overrides: dict[str, str] | None = None,
                       bases: list[tuple[str, yaml.Node | None]] | None = None) -> str:
    """One line per problem: ``where: key 'a.b': expected ..., got ...`` (where = file:line or --set)."""
    overrides = overrides or {}
    errors = []
    all_errors = err.errors()
    # speed is a number or a ramp mapping: report the branch the user meant, once.
    speed_given = [e["input"] for e in all_errors if tuple(e["loc"][:2]) == ("speed", "float")]
    speed_is_ramp = bool(speed_given) and isinstance(speed_given[0], dict)
    speed_reported = False
    for e in all_errors:
        loc = tuple(e["loc"])
        if loc[:1] == ("speed",) and len(loc) > 1 and loc[1] in ("float", "SpeedRamp"):
            if speed_is_ramp and loc[1] == "SpeedRamp":
                e = dict(e, loc=("speed",) + loc[2:])
            elif speed_is_ramp or speed_reported:
                continue
            else:
                e = dict(e, loc=("speed",), type="speed_type", input=speed_given[0] if speed_given else e.get("input"))
                speed_reported = True
        ctx_err = (e.get("ctx") or {}).get("error")
        if isinstance(ctx_err, KeyProblem):
            e = dict(e, loc=tuple(e["loc"]) + tuple(ctx_err.key.split(".")), type="key_problem")
        errors.append(e)

    def where(loc: tuple) -> str:
        key = ".".join(str(p) for p in loc)
        for o, text in overrides.items():
            if key and (key == o or key.startswith(o + ".") or o.startswith(key + ".")):
                return f"--set {text!r}"
        if not _has_path(root, loc):  # a value inherited through base: report it in its own file
            for base_source, base_root in bases or []:
                if loc and _has_path(base_root, loc):
                    return f"{base_source}:{_line_of(base_root, loc)}"
        line = _line_of(root, loc)
        return f"{source}:{line}" if line else source

    lines: list[str] = []
    missing: dict[tuple, list[str]] = {}
    for e in errors:
        loc, kind = tuple(e["loc"]), e["type"]
        key = ".".join(str(p) for p in loc) or "<top level>"
        if kind == "missing":
            missing.setdefault(loc[:-1], []).append(str(loc[-1]))
            continue
        got = e.get("input")
        shown = "" if isinstance(got, (dict, list)) and kind != "speed_type" else f", got {got!r}"
        if kind == "extra_forbidden" and key == "sweep":
            msg = ("unknown key 'sweep': this is a sweep config (run it with `gaitsim sweep`); an episode "
                   "config, or the base: of one, has no sweep: block")
        elif kind == "extra_forbidden":
            msg = f"unknown key '{key}'{suggest(key)}"
        elif kind == "speed_type":
            msg = f"key 'speed': {SPEED_EXPECTED}{shown}"
        elif kind == "key_problem":
            msg = f"key '{key}': {e['ctx']['error']}"
        else:
            template = _EXPECTED.get(kind)
            ctx = {k: _num(v) for k, v in (e.get("ctx") or {}).items()}
            expected = template.format(**ctx) if template else e["msg"].removeprefix("Value error, ")
            desc = _description(loc)
            msg = f"key '{key}': {expected}{f' ({desc})' if desc else ''}{shown}"
        lines.append(f"{where(loc)}: {msg}")
    for parent, names in missing.items():
        key = ".".join(str(p) for p in parent) or "<top level>"
        what = "key" if len(names) == 1 else "keys"
        lines.append(f"{where(parent)}: key '{key}': missing required {what} " + ", ".join(names))
    lines = list(dict.fromkeys(lines))
    if len(lines) > MAX_LINES:
        lines = lines[:MAX_LINES - 1] + [f"... and {len(lines) - MAX_LINES + 1} more problems"]
    return "\n".join(lines)


def parse_override(text: str) -> tuple[str, Any]:
    """``KEY=VALUE`` -> (key, YAML-parsed value). Raises ConfigError with the reason."""
    if "=" not in text:
        raise ConfigError(f"--set {text!r}: expected KEY=VALUE, e.g. --set feedback.k2=0.08")
    key, raw = text.split("=", 1)
    key = key.strip()
    if not key:
        raise ConfigError(f"--set {text!r}: the key before '=' is empty")
    try:
        value = yaml.safe_load(raw) if raw.strip() else None
    except yaml.YAMLError as exc:
        reason = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise ConfigError(f"--set {text!r}: cannot parse the value {raw!r} ({reason})") from None
    return key, value


def _list_index(items: list, part: str, path: str, key: str, source: str) -> int:
    """The position ``part`` names in the list at ``path`` (``speed_map.2.s``: point 2)."""
    if not part.isdigit() or int(part) >= len(items):
        raise ConfigError(f"{source}: key '{path}' is a list of {len(items)} items, so '{part}' in '{key}' "
                          f"must be an index 0-{len(items) - 1}")
    return int(part)


def set_dotted(data: dict, key: str, value: Any, source: str = "--set") -> None:
    """Set ``data[a][b]...`` for ``key = 'a.b...'``; a number selects a list item (``speed_map.0.s``)."""
    parts = key.split(".")
    node: Any = data
    for i, part in enumerate(parts[:-1]):
        path = ".".join(parts[:i + 1])
        if isinstance(node, list):
            node = node[_list_index(node, part, ".".join(parts[:i]), key, source)]
            if not isinstance(node, dict):
                raise ConfigError(f"{source}: key '{path}' is not a section, cannot set '{key}'")
            continue
        child = node.get(part)
        if child is None or not isinstance(child, (dict, list)):
            if child is not None and part == "speed":
                child = {}
            elif child is not None:
                raise ConfigError(f"{source}: key '{path}' is not a section, cannot set '{key}'")
            node[part] = child = {}
        node = child
    if isinstance(node, list):
        node[_list_index(node, parts[-1], ".".join(parts[:-1]), key, source)] = value
    else:
        node[parts[-1]] = value


def _duplicate_key(node: yaml.Node | None, prefix: str = "") -> str | None:
    """'key' (line a and b) of the first mapping key given twice, which YAML would silently drop."""
    if isinstance(node, yaml.MappingNode):
        seen: dict[str, int] = {}
        for k, v in node.value:
            name = f"{prefix}{k.value}"
            if name in seen:
                return f"{seen[name]}: key '{name}' is given twice (lines {seen[name]} and {k.start_mark.line + 1})"
            seen[name] = k.start_mark.line + 1
            found = _duplicate_key(v, name + ".")
            if found:
                return found
    elif isinstance(node, yaml.SequenceNode):
        for i, item in enumerate(node.value):
            found = _duplicate_key(item, f"{prefix}{i}.")
            if found:
                return found
    return None


def read_yaml(path: str | Path) -> tuple[dict, yaml.Node | None]:
    """A YAML file as a mapping, with its node tree for line numbers; ConfigError otherwise."""
    path = Path(path)
    if not path.exists():
        raise ConfigError(f"{path}: config file does not exist")
    if path.is_dir():
        raise ConfigError(f"{path}: is a directory, expected a YAML config file")
    try:
        text = path.read_text()
        root = yaml.compose(text)
        data = yaml.safe_load(text)
    except UnicodeDecodeError:
        raise ConfigError(f"{path}: not a text file, expected YAML") from None
    except OSError as exc:
        raise ConfigError(f"{path}: cannot read the config file ({exc.strerror})") from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f":{mark.line + 1}" if mark else ""
        raise ConfigError(f"{path}{where}: not valid YAML ({getattr(exc, 'problem', exc)})") from None
    if data is None:
        raise ConfigError(f"{path}: the config file is empty, expected a mapping of keys")
    if not isinstance(data, dict):
        raise ConfigError(f"{path}: expected a mapping of keys at the top level, got a {type(data).__name__}")
    dup = _duplicate_key(root)
    if dup:
        raise ConfigError(f"{path}:{dup}")
    return data, root


def _merge(defaults: dict, data: dict) -> dict:
    """``data`` laid over ``defaults``, section by section, so a partial section keeps the rest."""
    out = dict(defaults)
    for k, v in data.items():
        out[k] = _merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out


def config_from_dict(data: dict, source: str = "<config>", base_dir: Path | None = None,
                     overrides: list[str] | None = None, root: yaml.Node | None = None,
                     bases: list[tuple[str, yaml.Node | None]] | None = None) -> EpisodeConfig:
    """Validate a mapping (plus ``KEY=VALUE`` overrides) into a resolved EpisodeConfig.

    ``data`` is not modified (overrides go into a deep copy). ``bases``: (file, node tree) of the
    ``base:`` files under ``source``, so that a bad value that came from one is reported there.
    """
    data = _merge(EpisodeConfig().model_dump(mode="json"), copy.deepcopy(data))
    overridden: dict[str, str] = {}
    for text in overrides or []:
        key, value = parse_override(text)
        head = key.split(".")[0]
        if head not in EpisodeConfig.model_fields:
            raise ConfigError(f"--set {text!r}: unknown key '{key}'{suggest(key)}")
        set_dotted(data, key, value, f"--set {text!r}")
        overridden[key] = text
    try:
        cfg = EpisodeConfig.model_validate(data)
    except ValidationError as err:
        raise ConfigError(_format_validation(err, source, root, overridden, bases)) from None
    _refuse_shadowed(cfg, overridden)
    if cfg.model.urdf and base_dir is not None and not Path(cfg.model.urdf).is_absolute():
        cfg.model.urdf = str((base_dir / cfg.model.urdf).resolve())
    if cfg.model.urdf and not Path(cfg.model.urdf).is_file():
        by_set = [t for k, t in overridden.items() if k in ("model", "model.urdf")]
        line = _line_of(root, ("model", "urdf"))
        at = f"--set {by_set[-1]!r}" if by_set else (f"{source}:{line}" if line else source)
        what = "is a folder, expected a URDF file" if Path(cfg.model.urdf).is_dir() else "does not exist"
        raise ConfigError(f"{at}: key 'model.urdf': {cfg.model.urdf} {what}")
    return cfg


def _refuse_shadowed(cfg: EpisodeConfig, overridden: dict[str, str]) -> None:
    """An override of a cpg/pd key that the speed_map gives would change nothing: refuse it."""
    given = set(cfg.speed_map[0].given()) if cfg.speed_map else set()
    for param in given:
        key = SHADOWED_KEY[param]
        if key in overridden:
            raise ConfigError(
                f"--set {overridden[key]!r}: key '{key}' would have no effect: the speed_map gives '{param}' "
                f"at each of its {len(cfg.speed_map)} points, which shadows '{key}'; set it per point "
                f"(speed_map.N.{param}=VALUE, N = 0..{len(cfg.speed_map) - 1}) or give a speed_map without it")


def load_raw(path: str | Path, _seen: tuple = (), _chain: list | None = None) -> tuple[dict, yaml.Node | None]:
    """A config file's mapping with its ``base:`` chain laid under it and relative paths made absolute.

    ``base: other.yaml`` (relative to this file) lets a config state only what differs from
    another, e.g. ``trot.yaml`` is ``model.yaml`` with ``feedback.k2: 0``.
    """
    given, path = Path(path), Path(path).resolve()
    if path in _seen:
        raise ConfigError(f"{path}: key 'base': circular base chain {[str(p) for p in _seen]}")
    data, root = read_yaml(given if not _seen else path)  # messages name the file as the user typed it
    if _chain is not None:  # (file, node tree) of each file in the chain, for error lines
        _chain.append((str(path), root))
    model = data.get("model")
    urdf = model.get("urdf") if isinstance(model, dict) else None
    if isinstance(urdf, str) and not Path(urdf).is_absolute():
        data["model"] = {**model, "urdf": str((path.parent / urdf).resolve())}
    base = data.pop("base", None)
    if base is None:
        return data, root
    if not isinstance(base, str):
        raise ConfigError(f"{path}:{_line_of(root, ('base',))}: key 'base': expected a path to a YAML file")
    if not (path.parent / base).is_file():
        raise ConfigError(f"{path}:{_line_of(root, ('base',))}: key 'base': {(path.parent / base).resolve()} "
                          "does not exist" + (" or is a folder" if (path.parent / base).exists() else ""))
    parent, _ = load_raw(path.parent / base, _seen + (path,), _chain)
    return _merge(parent, data), root


def load_config(path: str | Path, overrides: list[str] | None = None) -> EpisodeConfig:
    """Load (following ``base:``), override and validate an episode config file. Raises ConfigError."""
    chain: list = []
    data, root = load_raw(path, _chain=chain)
    return config_from_dict(data, str(path), Path(path).resolve().parent, overrides, root, bases=chain[1:])


# --------------------------------------------------------------------------------------------
# Documentation of every key (docs/config.md is this function's output; a test keeps it current)

def config_reference(obj: BaseModel | None = None, prefix: str = "") -> list[str]:
    """Markdown table rows (key, type, default, meaning) for every key, defaults read from an instance."""
    obj = obj if obj is not None else EpisodeConfig()
    rows = []
    for name, field in type(obj).model_fields.items():
        key = prefix + name
        value = getattr(obj, name)
        if isinstance(value, BaseModel) and not isinstance(value, SpeedRamp):
            rows.extend(config_reference(value, key + "."))
            continue
        ann = field.annotation
        typ = getattr(ann, "__name__", None) or str(ann).replace("typing.", "")
        default = "null" if value is None else ("[]" if value == [] else repr(value))
        rows.append(f"| `{key}` | {typ} | {default} | {field.description or ''} |")
    return rows


def config_markdown() -> str:
    head = ["# Config keys", "",
            "Generated by `python3 -m gaitsim.config` from the schema in `gaitsim/config.py` "
            "(tests/test_docs.py keeps it current). Units are SI, angles radians. "
            "`configs/model.yaml` sets the values the reproduction uses; a key left out takes the "
            "default below. `base: FILE` (relative to the config) lays another config underneath. "
            "`speed` is a number or a ramp `{start, end, accel, hold}`; `speed_map` is a list of "
            "`{speed, s, tr, stance_hip_target, stance_hip_kp, stance_length_kp, swing_length_target, "
            "swing_length_kp}` points. PD sections `pd.swing` and `pd.stance` each take "
            "`hip_target, hip_kp, hip_kd, length_target, length_kp, length_kd`.", "",
            "| key | type | default | meaning |", "|---|---|---|---|"]
    return "\n".join(head + config_reference()) + "\n"


if __name__ == "__main__":
    print(config_markdown(), end="")
