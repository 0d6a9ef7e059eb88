"""Episode configuration: the schema, YAML loading, ``--set`` overrides and clear errors.

Every key is documented in ``docs/config.md``. Units are SI; angles are radians.
A config is *resolved* once (defaults filled, paths made absolute, overrides applied) and
that resolved form is what an HDF5 file stores, so an episode can be rerun from its file.
"""
from __future__ import annotations

import difflib
from pathlib import Path
from typing import Any, Literal, Optional, Union

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator


class ConfigError(ValueError):
    """A config that cannot be used; the message names the file, the key and what was expected."""


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", validate_assignment=True)


PositiveFloat = Field(gt=0)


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
                             length_target=0.057, length_kp=1860.0, length_kd=40.0)
    stance: PhasePD = PhasePD(hip_target=-0.438, hip_kp=8.13, hip_kd=1.0,
                              length_target=0.130, length_kp=1970.0, length_kd=40.0)


class CPGConfig(_Strict):
    """Matsuoka half-centre oscillators, one per leg (model-notes.md values)."""

    tr: float = Field(0.0473, gt=0, description="rise time constant of u, s")
    ta: float = Field(0.6, gt=0, description="adaptation time constant of v, s")
    s: float = Field(1.71, description="tonic input")
    beta: float = Field(3.0, ge=0, description="self-inhibition (adaptation) gain")
    a: float = Field(-0.3, le=0, description="contralateral weight (LF-RF, LH-RH)")
    b: float = Field(-0.8, le=0, description="ipsilateral weight (LF-LH, RF-RH)")
    c: float = Field(-2.0, le=0, description="extensor-flexor mutual inhibition weight")
    init_noise: float = Field(0.5, ge=0, description="amplitude of the seeded random initial state")


class FeedbackConfig(_Strict):
    k1: float = Field(3.0, ge=0, description="hip-angle feedback gain, 1/rad")
    k2: float = Field(0.0, ge=0, description="leg-loading feedback gain, 1/N")
    theta0: float = Field(-0.262, description="hip reference angle of the hip feedback, rad")
    hip_reference: Literal["torso", "vertical"] = "torso"
    load_filter_tau: float = Field(0.0, ge=0, description="first-order low-pass of the foot load, s (0 = raw)")


class SpeedPoint(_Strict):
    """The speed parameters at one target speed; between points they are linearly interpolated."""

    speed: float = Field(gt=0, description="target forward speed, m/s")
    s: float
    tr: float = Field(gt=0)
    stance_hip_target: float
    stance_hip_kp: float = Field(ge=0)
    stance_length_kp: float = Field(ge=0)
    swing_length_target: float = Field(gt=0)
    swing_length_kp: float = Field(ge=0)


SPEED_PARAMETERS = ("s", "tr", "stance_hip_target", "stance_hip_kp", "stance_length_kp",
                    "swing_length_target", "swing_length_kp")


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
    timestep: float = Field(0.001, gt=0, le=0.01, description="physics step, s")
    solver_iterations: int = Field(50, ge=1, le=1000)
    gravity: float = Field(9.81, gt=0)
    ground_friction: float = Field(1.0, ge=0)
    foot_friction: float = Field(1.0, ge=0)
    contact_stiffness: Optional[float] = Field(None, gt=0, description="foot contact stiffness, N/m (None = rigid)")
    contact_damping: Optional[float] = Field(None, gt=0, description="foot contact damping, N s/m")
    record_rate: float = Field(500.0, ge=200, description="trace sampling rate, Hz")

    @model_validator(mode="after")
    def _soft_contact_pair(self):
        if (self.contact_stiffness is None) != (self.contact_damping is None):
            raise ValueError("contact_stiffness and contact_damping must be given together")
        return self


class ModelConfig(_Strict):
    urdf: Optional[str] = Field(None, description="URDF path (relative to the config file); None = bundled")


class InitialConfig(_Strict):
    height: Optional[float] = Field(None, gt=0, description="torso height at t=0, m (None = standing on stance legs)")
    vx: float = Field(0.0, description="forward speed at t=0, m/s")
    pitch: float = Field(0.0, description="torso pitch at t=0, rad (positive nose-down)")
    hip: float = Field(0.0, description="hip angle of every leg at t=0, rad")


class TerminationConfig(_Strict):
    min_height: float = Field(0.03, description="episode ends as 'fell' when the torso centre is lower, m")
    max_pitch: float = Field(0.8, gt=0, description="episode ends as 'fell' beyond this |pitch|, rad")


class AnalysisConfig(_Strict):
    warmup: float = Field(5.0, ge=0, description="time discarded before classification, s")
    level_threshold: float = Field(0.05, gt=0, lt=0.5, description="|lag| below this is 'level' (fraction of stride)")
    tilt_threshold: float = Field(0.0035, gt=0, description="|late-stance pitch| above this is tilted, rad")
    late_stance: float = Field(0.5, gt=0, le=1, description="latter fraction of a pair's stance used for tilt")
    steady_strides: int = Field(10, ge=1, description="strides of one gait that make it steady")


class EpisodeConfig(_Strict):
    """One episode. ``speed`` selects the speed parameters from ``speed_map``."""

    name: str = "episode"
    speed: Union[float, SpeedRamp] = 1.1
    duration: float = Field(20.0, gt=0, le=3600)
    seed: int = Field(0, ge=0)
    speed_map: list[SpeedPoint] = Field(default_factory=list)
    cpg: CPGConfig = CPGConfig()
    feedback: FeedbackConfig = FeedbackConfig()
    pd: PDConfig = PDConfig()
    physics: PhysicsConfig = PhysicsConfig()
    model: ModelConfig = ModelConfig()
    initial: InitialConfig = InitialConfig()
    termination: TerminationConfig = TerminationConfig()
    analysis: AnalysisConfig = AnalysisConfig()

    @model_validator(mode="after")
    def _speed_covered(self):
        if isinstance(self.speed, (int, float)) and self.speed <= 0:
            raise ValueError("speed must be > 0 m/s")
        if not self.speed_map:
            return self
        speeds = [p.speed for p in self.speed_map]
        if speeds != sorted(speeds) or len(set(speeds)) != len(speeds):
            raise ValueError("speed_map speeds must be strictly increasing")
        lo_hi = (self.speed.lo, self.speed.hi) if isinstance(self.speed, SpeedRamp) else (self.speed, self.speed)
        if lo_hi[0] < speeds[0] - 1e-9 or lo_hi[1] > speeds[-1] + 1e-9:
            raise ValueError(f"speed {lo_hi[0]:g}..{lo_hi[1]:g} m/s is outside the speed_map range "
                             f"{speeds[0]:g}..{speeds[-1]:g} m/s")
        return self

    def speed_at(self, t: float) -> float:
        return self.speed.at(t) if isinstance(self.speed, SpeedRamp) else float(self.speed)

    def urdf_path(self) -> Path:
        from gaitsim.model import bundled_urdf
        return Path(self.model.urdf) if self.model.urdf else bundled_urdf()

    def to_yaml(self) -> str:
        return yaml.safe_dump(self.model_dump(mode="json"), sort_keys=False)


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


def suggest(key: str) -> str:
    close = difflib.get_close_matches(key, valid_keys(), n=1, cutoff=0.6)
    return f" (did you mean '{close[0]}'?)" if close else ""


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


def _format_validation(err: ValidationError, source: str, root: yaml.Node | None) -> str:
    lines = []
    for e in err.errors():
        loc = tuple(p for p in e["loc"] if not (isinstance(p, str) and p in ("float", "SpeedRamp")))
        key = ".".join(str(p) for p in loc) or "<top level>"
        where = _line_of(root, loc)
        at = f"{source}:{where}" if where else source
        if e["type"] == "extra_forbidden":
            msg = f"unknown key '{key}'{suggest(key)}"
        else:
            got = e.get("input")
            shown = "" if isinstance(got, (dict, list)) else f" (got {got!r})"
            msg = f"key '{key}': {e['msg']}{shown}"
        if msg not in [m.split(": ", 1)[-1] for m in lines]:
            lines.append(f"{at}: {msg}")
    return "\n".join(dict.fromkeys(lines))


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
        raise ConfigError(f"--set {text!r}: cannot parse value {raw!r}: {exc}") from None
    return key, value


def set_dotted(data: dict, key: str, value: Any, source: str = "--set") -> None:
    parts = key.split(".")
    node = data
    for i, part in enumerate(parts[:-1]):
        child = node.get(part)
        if child is None or not isinstance(child, dict):
            if child is not None and part == "speed":
                child = {}
            elif child is not None:
                raise ConfigError(f"{source}: key '{'.'.join(parts[:i + 1])}' is not a section, cannot set '{key}'")
            node[part] = child = {}
        node = child
    node[parts[-1]] = value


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
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f":{mark.line + 1}" if mark else ""
        raise ConfigError(f"{path}{where}: not valid YAML ({getattr(exc, 'problem', exc)})") from None
    if data is None:
        raise ConfigError(f"{path}: the config file is empty, expected a mapping of keys")
    if not isinstance(data, dict):
        raise ConfigError(f"{path}: expected a mapping of keys at the top level, got a {type(data).__name__}")
    return data, root


def _merge(defaults: dict, data: dict) -> dict:
    """``data`` laid over ``defaults``, section by section, so a partial section keeps the rest."""
    out = dict(defaults)
    for k, v in data.items():
        out[k] = _merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out


def config_from_dict(data: dict, source: str = "<config>", base_dir: Path | None = None,
                     overrides: list[str] | None = None, root: yaml.Node | None = None) -> EpisodeConfig:
    """Validate a mapping (plus ``KEY=VALUE`` overrides) into a resolved EpisodeConfig."""
    data = _merge(EpisodeConfig().model_dump(mode="json"), data)
    for text in overrides or []:
        key, value = parse_override(text)
        head = key.split(".")[0]
        if head not in EpisodeConfig.model_fields:
            raise ConfigError(f"--set {text!r}: unknown key '{key}'{suggest(key)}")
        set_dotted(data, key, value)
    try:
        cfg = EpisodeConfig.model_validate(data)
    except ValidationError as err:
        raise ConfigError(_format_validation(err, source, root)) from None
    if cfg.model.urdf and base_dir is not None and not Path(cfg.model.urdf).is_absolute():
        cfg.model.urdf = str((base_dir / cfg.model.urdf).resolve())
    if cfg.model.urdf and not Path(cfg.model.urdf).exists():
        raise ConfigError(f"{source}: key 'model.urdf': file {cfg.model.urdf} does not exist")
    return cfg


def load_config(path: str | Path, overrides: list[str] | None = None) -> EpisodeConfig:
    """Load, override and validate an episode config file. Raises ConfigError."""
    data, root = read_yaml(path)
    return config_from_dict(data, str(path), Path(path).resolve().parent, overrides, root)
