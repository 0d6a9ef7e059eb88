"""Per-episode summary: speed, stride, duty factors, lags, gait, tilts, frequency ratio."""
from __future__ import annotations

import warnings
from collections import Counter
from pathlib import Path

import numpy as np

from gaitsim.analysis.events import swing_onsets
from gaitsim.analysis.footfalls import FOOTFALL_ORDER, circular_mean, episode_footfalls, stance
from gaitsim.analysis.gaits import episode_gait, most_common_state, strides
from gaitsim.analysis.tilt import stance_differences, stride_tilts
from gaitsim.config import AnalysisConfig
from gaitsim.record import read_episode, stored_config


def _analysis_config(attrs: dict) -> AnalysisConfig:
    """The analysis settings stored with an episode; the defaults, with a warning, for a file whose
    stored settings do not validate (a file from another config version)."""
    try:
        return AnalysisConfig.model_validate(stored_config(attrs).get("analysis", {}))
    except Exception as e:
        warnings.warn(f"episode {attrs.get('name', '?')}: its stored analysis settings do not validate "
                      f"({type(e).__name__}: {str(e).splitlines()[0]}); classified with the defaults", stacklevel=2)
        return AnalysisConfig()


def episode_params(attrs: dict) -> dict:
    """The setting an episode file was run at, from its stored config: k2, whether it is a ramp
    (and which), the constant-speed target, seed, initial pitch, push and pitch damper."""
    cfg = stored_config(attrs)
    speed = cfg["speed"]
    ramp = isinstance(speed, dict)
    return {"k2": float(cfg["feedback"]["k2"]), "ramp": ramp,
            "ramp_kind": ("accel" if speed["end"] > speed["start"] else "decel") if ramp else "",
            "ramp_accel": float(speed["accel"]) if ramp else float("nan"),
            "ramp_start": float(speed["start"]) if ramp else float("nan"),
            "ramp_end": float(speed["end"]) if ramp else float("nan"),
            "speed_param": float("nan") if ramp else float(speed),
            "seed": int(cfg["seed"]), "initial_pitch": float(cfg["initial"]["pitch"]),
            "push": float((cfg.get("perturbation") or {}).get("push", 0.0)),
            "pitch_damping": float((cfg.get("perturbation") or {}).get("pitch_damping", 0.0))}


def planned_target(attrs: dict, warmup: float) -> float:
    """The mean target speed the episode was configured to hold after the warm-up, from its stored config: for an
    episode that ended (fell) before the warm-up, so that its row still names the speed it was run at. Past the
    start-up a constant-speed episode's target is its `speed`; a ramp's is averaged over [warmup, duration]."""
    from gaitsim.config import SpeedRamp
    if "config" not in attrs:
        return float("nan")
    cfg = stored_config(attrs)
    speed, duration = cfg.get("speed"), float(cfg.get("duration", warmup))
    if not isinstance(speed, dict):
        return float(speed) if speed is not None else float("nan")
    ramp = SpeedRamp.model_validate(speed)
    t = np.linspace(warmup, max(warmup, duration), 201)
    return float(np.mean([ramp.at(x) for x in t]))


def stride_harmonics(time: np.ndarray, pitch: np.ndarray, strides_: list) -> np.ndarray:
    """Per stride (rows; strides with fewer than 8 samples left out): the complex once- and
    twice-per-stride parts of the pitch, phase 0 at the stride's start (its LF swing onset).

    Each stride's pitch (less its mean) is projected on exp(-i 2 pi k phase), k = 1, 2; the
    modulus is the amplitude in rad."""
    rows = []
    for s in strides_:
        sel = slice(*np.searchsorted(time, (s.start, s.start + s.period)))   # [start, start + period)
        if sel.stop - sel.start < 8:
            continue
        ph = 2 * np.pi * (time[sel] - s.start) / s.period
        x = pitch[sel] - pitch[sel].mean()
        rows.append([2 * np.mean(x * np.exp(-1j * k * ph)) for k in (1, 2)])
    return np.array(rows, dtype=complex).reshape(-1, 2)


def pitch_harmonics(time: np.ndarray, pitch: np.ndarray, strides_: list) -> tuple[float, float]:
    """Median amplitudes (rad) of the pitch oscillation once per stride (1x) and twice per stride (2x).

    2x dominating is the paper's 1:2 leg:body rhythm (walks), 1x its 1:1 (gallops)."""
    h = stride_harmonics(time, pitch, strides_)
    if len(h) == 0:
        return float("nan"), float("nan")
    a1, a2 = np.median(np.abs(h), axis=0)
    return float(a1), float(a2)


def leg_body_rhythm(a1: float, a2: float, margin: float = 1.5) -> str:
    """'1:2' if the twice-per-stride pitch component is margin x larger, '1:1' if the once-per-stride one is."""
    if not (np.isfinite(a1) and np.isfinite(a2)):
        return "none"
    if a2 > margin * a1:
        return "1:2"
    if a1 > margin * a2:
        return "1:1"
    return "mixed"


def _median(values) -> float:
    v = np.asarray(values, dtype=float)
    v = v[np.isfinite(v)]
    return float(np.median(v)) if len(v) else float("nan")


def _stride_figures() -> dict:
    """The figures ``summarize`` measures over the gait's strides, as they read without them (NaN, 'none', 0):
    every row has every column, so a table of episodes that never got two strides still has them all."""
    from gaitsim import LEGS
    text = {"gait_counts": "", "footfall_order": "none", "leg_body": "none", "tilt_pair1": "none",
            "tilt_pair2": "none"}
    numbers = ["stride_period", "stride_frequency", *(f"{k}_{leg}" for leg in LEGS for k in ("duty", "cpg_duty")),
               "duty_factor", "flight_fraction", "flight_fraction_raw", "lag1", "lag2", "rf_phase",
               "footfall_match", "diagonality_left", "diagonality_right", "diagonality", "pitch_mean",
               "pitch_amplitude", "pitch_1x", "pitch_2x", "pitch_pair1", "load_diff_pair1", "pitch_pair2",
               "load_diff_pair2", "stance_diff_pair1", "stance_diff_pair2", "foot_slide_fore", "foot_slide_hind"]
    return {"speed": float("nan"), "gait_strides": 0, "footfall_strides": 0, **text,
            **dict.fromkeys(numbers, float("nan"))}


def summarize(traces: dict, attrs: dict, analysis: AnalysisConfig | None = None) -> dict:
    """All per-episode figures after the warm-up. Stride, duty, flight, lags, tilts and rhythm are
    measured over the strides that carry the episode's gait (the longest run's label)."""
    from gaitsim import LEGS

    a = analysis or _analysis_config(attrs)
    time = traces["time"]
    sel = time >= a.warmup
    row = {"name": attrs.get("name", ""), "seed": int(attrs.get("seed", -1)), "status": attrs.get("status", "?"),
           "end_time": float(attrs.get("end_time", time[-1] if len(time) else 0.0)),
           # how legs/load was recorded: files made before the interval means hold samples (docs/hdf5.md)
           "load_record": (attrs.get("physics") or {}).get("load_record", "sampled")}
    target = traces["body/speed_target"]
    row["speed_target"] = float(target[sel].mean()) if sel.any() else planned_target(attrs, a.warmup)
    if sel.sum() < 10:
        row.update(_stride_figures(), gait="none", steady=False, strides=0)
        return row
    t = time[sel]
    x = traces["body/x"][sel]
    row["speed"] = float((x[-1] - x[0]) / (t[-1] - t[0]))
    st = strides(swing_onsets(traces), a.level_threshold, t_from=a.warmup)
    row["strides"] = len(st)
    if len(st) < 2:
        row.update({**_stride_figures(), "speed": row["speed"]}, gait="none", steady=False)
        return row
    gait, steady, counts = episode_gait(st, a.steady_strides)
    row["gait"], row["steady"] = gait, steady
    row["gait_counts"] = ";".join(f"{g}:{n}" for g, n in sorted(counts.items()))
    mine = [s for s in st if s.gait == gait] or st
    row["gait_strides"] = len(mine)
    period = _median([s.period for s in mine])
    row["stride_period"] = period
    row["stride_frequency"] = 1.0 / period
    inside = np.zeros(len(time), bool)
    for s in mine:
        inside |= (time >= s.start) & (time < s.start + s.period)
    # duty and flight from the feet with their impact bounces filled (footfalls.stance); the raw
    # contact's flight, bounces counted as air, is kept beside it for comparison
    raw = traces["legs/contact"][inside]
    contact = stance(traces["legs/contact"], time)[inside]
    swing = traces["legs/swing"][inside]
    for j, leg in enumerate(LEGS):
        row[f"duty_{leg}"] = float(contact[:, j].mean())
        row[f"cpg_duty_{leg}"] = float(1.0 - swing[:, j].mean())
    row["duty_factor"] = float(contact.mean())
    row["flight_fraction"] = float((~contact.any(axis=1)).mean())
    row["flight_fraction_raw"] = float((~raw.any(axis=1)).mean())
    row["lag1"] = _median([s.lag1 for s in mine])
    row["lag2"] = _median([s.lag2 for s in mine])
    row["rf_phase"] = _median([s.rf_phase for s in mine])
    # the same strides read from the feet (a consistency check on the swing-onset name)
    feet = episode_footfalls(traces, mine, a.level_threshold)
    orders = [o for o, _, _ in feet if o != "none"]
    row["footfall_order"] = Counter(orders).most_common(1)[0][0] if orders else "none"
    row["footfall_strides"] = len(orders)   # the gait's strides in which every foot landed once
    row["footfall_match"] = (sum(o == FOOTFALL_ORDER.get(gait) for o in orders) / len(orders)
                             if orders else float("nan"))
    row["diagonality_left"] = circular_mean([l for _, l, _ in feet])
    row["diagonality_right"] = circular_mean([r for _, _, r in feet])
    row["diagonality"] = circular_mean([x for _, l, r in feet for x in (l, r)])
    pitch = traces["body/pitch"]
    row["pitch_mean"] = float(pitch[sel].mean())
    row["pitch_amplitude"] = float(np.percentile(pitch[sel], 95) - np.percentile(pitch[sel], 5)) / 2
    a1, a2 = pitch_harmonics(time, pitch, mine)
    row["pitch_1x"], row["pitch_2x"] = a1, a2
    row["leg_body"] = leg_body_rhythm(a1, a2)
    tilts = stride_tilts(traces, mine, a.late_stance, a.tilt_threshold)
    for k, name in enumerate(("pair1", "pair2")):
        row[f"tilt_{name}"] = most_common_state(r[k] for r in tilts)
        row[f"pitch_{name}"] = _median([r[2 + k] for r in tilts])
        row[f"load_diff_{name}"] = _median([r[4 + k] for r in tilts])
    stances = stance_differences(traces, mine)   # fore - hind stance, stride: what the load feedback itself does
    for k, name in enumerate(("pair1", "pair2")):
        row[f"stance_diff_{name}"] = _median([r[k] for r in stances])
    row.update(_foot_slides(traces, attrs, a.warmup))
    return row


def _foot_slides(traces: dict, attrs: dict, t_from: float) -> dict:
    """Median slide of one contact (m, + forward) of the fore and of the hind feet after ``t_from``
    (kinematics.foot_slides; NaN without the legs' angles and lengths or a gaitsim quadruped's body)."""
    from gaitsim import LEGS
    from gaitsim.analysis.kinematics import BodyShapeError, foot_slides, skeleton_of
    slides = []
    if "legs/hip_angle" in traces and "legs/length" in traces:
        try:
            slides = foot_slides(traces, skeleton_of(attrs), t_from=t_from)
        except BodyShapeError:
            pass
    fore = [LEGS[c["leg"]].endswith("F") for c in slides]
    return {"foot_slide_fore": _median([c["slide"] for c, f in zip(slides, fore) if f]),
            "foot_slide_hind": _median([c["slide"] for c, f in zip(slides, fore) if not f])}


def gait_timeline(traces: dict, attrs: dict, analysis: AnalysisConfig | None = None) -> list[dict]:
    """Gait stride by stride (for ramps): start time, target speed, measured speed, lags, gait,
    footfall order, and each pair's tilt (``tilt_pair1``/``tilt_pair2``, as in the 3x3 table) with
    its mean late-stance pitch (rad, positive nose-down).

    Strides start after the config's start-up blend (``initial.startup``), not the warm-up: a
    ramp's first speeds matter."""
    a = analysis or _analysis_config(attrs)
    time = traces["time"]
    onsets = swing_onsets(traces)
    try:
        t_from = float(stored_config(attrs)["initial"].get("startup", 0.0))
    except Exception:
        t_from = 0.0
    out = []
    st = strides(onsets, a.level_threshold, t_from=t_from)
    tilts = stride_tilts(traces, st, a.late_stance, a.tilt_threshold)
    for s, (order, _, _), tilt in zip(st, episode_footfalls(traces, st, a.level_threshold), tilts):
        i0, i1 = np.searchsorted(time, [s.start, s.start + s.period])
        i1 = min(i1, len(time) - 1)
        if i1 <= i0:
            continue
        speed = (traces["body/x"][i1] - traces["body/x"][i0]) / (time[i1] - time[i0])
        out.append({"time": s.start, "speed_target": float(traces["body/speed_target"][i0]),
                    "speed": float(speed), "period": s.period, "lag1": s.lag1, "lag2": s.lag2, "gait": s.gait,
                    "footfall_order": order, "tilt_pair1": tilt[0], "tilt_pair2": tilt[1],
                    "pitch_pair1": tilt[2], "pitch_pair2": tilt[3]})
    return out


def classify_file(path: str | Path, analysis: AnalysisConfig | None = None) -> dict:
    """Read one episode file and summarize it (raises EpisodeFileError for a bad file)."""
    traces, attrs = read_episode(path)
    row = summarize(traces, attrs, analysis)
    p = episode_params(attrs)
    row.update(k2=p["k2"], ramp=p["ramp"], push=p["push"])  # what the 3x3 table needs (table.rule_population)
    row["file"] = str(path)
    return row


def timeline_runs(timeline: list[dict]) -> list[list]:
    """Consecutive strides of one gait in a ``gait_timeline``: [gait, first target speed, last, strides]."""
    runs: list[list] = []
    for s in timeline:
        if runs and runs[-1][0] == s["gait"]:
            runs[-1][2], runs[-1][3] = s["speed_target"], runs[-1][3] + 1
        else:
            runs.append([s["gait"], s["speed_target"], s["speed_target"], 1])
    return runs


def established_gaits(timeline: list[dict], min_strides: int = 5) -> list[tuple[str, float]]:
    """The gaits a ramp held for >= min_strides strides in a row, in order, repeats merged:
    (gait, target speed where it set in)."""
    out: list[tuple[str, float]] = []
    for g, first, _, n in timeline_runs(timeline):
        if n >= min_strides and (not out or out[-1][0] != g):
            out.append((g, first))
    return out


def final_walk(timeline: list[dict], min_strides: int = 3) -> str:
    """The walk a ramp ends in: the gait of its last run of >= min_strides walk strides, or 'none'."""
    from gaitsim.analysis.gaits import FAMILY
    runs = [g for g, _, _, n in timeline_runs(timeline) if FAMILY.get(g) == "walk" and n >= min_strides]
    return runs[-1] if runs else "none"
