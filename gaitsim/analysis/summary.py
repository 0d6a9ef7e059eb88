"""Per-episode summary: speed, stride, duty factors, lags, gait, tilts, frequency ratio."""
from __future__ import annotations

from collections import Counter
from pathlib import Path

import numpy as np
import yaml

from gaitsim.analysis.events import rising_edges
from gaitsim.analysis.gaits import episode_gait, strides
from gaitsim.analysis.tilt import late_stance_tilts
from gaitsim.config import AnalysisConfig
from gaitsim.record import read_episode


def _analysis_config(attrs: dict) -> AnalysisConfig:
    try:
        return AnalysisConfig.model_validate(yaml.safe_load(attrs["config"]).get("analysis", {}))
    except Exception:  # a file from another config version: defaults
        return AnalysisConfig()


def body_frequency(pitch: np.ndarray, dt: float, fmin: float = 0.3) -> float:
    """Dominant frequency of the pitch oscillation (Hz), from the FFT peak above fmin."""
    x = pitch - pitch.mean()
    if len(x) < 16:
        return float("nan")
    spec = np.abs(np.fft.rfft(x * np.hanning(len(x))))
    freq = np.fft.rfftfreq(len(x), dt)
    ok = freq >= fmin
    return float(freq[ok][np.argmax(spec[ok])]) if ok.any() else float("nan")


def summarize(traces: dict, attrs: dict, analysis: AnalysisConfig | None = None) -> dict:
    """All per-episode figures, computed from the traces after the warm-up."""
    a = analysis or _analysis_config(attrs)
    time = traces["time"]
    sel = time >= a.warmup
    row = {"name": attrs.get("name", ""), "seed": int(attrs.get("seed", -1)), "status": attrs.get("status", "?"),
           "end_time": float(attrs.get("end_time", time[-1] if len(time) else 0.0))}
    target = traces["body/speed_target"]
    row["speed_target"] = float(target[sel].mean()) if sel.any() else float("nan")
    if sel.sum() < 10:
        row.update(gait="none", steady=False, strides=0)
        return row
    t = time[sel]
    x = traces["body/x"][sel]
    row["speed"] = float((x[-1] - x[0]) / (t[-1] - t[0]))
    onsets = rising_edges(traces["legs/swing"], time)
    st = strides(onsets, a.level_threshold, t_from=a.warmup)
    row["strides"] = len(st)
    if len(st) < 2:
        row.update(gait="none", steady=False)
        return row
    period = float(np.median([s.period for s in st]))
    row["stride_period"] = period
    row["stride_frequency"] = 1.0 / period
    contact = traces["legs/contact"][sel]
    swing = traces["legs/swing"][sel]
    from gaitsim import LEGS
    for j, leg in enumerate(LEGS):
        row[f"duty_{leg}"] = float(contact[:, j].mean())
        row[f"cpg_duty_{leg}"] = float(1.0 - swing[:, j].mean())
    row["duty_factor"] = float(contact.mean())
    row["flight_fraction"] = float((~contact.any(axis=1)).mean())
    lag1 = np.array([s.lag1 for s in st])
    lag2 = np.array([s.lag2 for s in st])
    fore = np.array([s.phase[1] for s in st])
    row["lag1"] = float(np.nanmedian(lag1)) if np.isfinite(lag1).any() else float("nan")
    row["lag2"] = float(np.nanmedian(lag2)) if np.isfinite(lag2).any() else float("nan")
    row["lag_fore"] = float(np.nanmedian(fore)) if np.isfinite(fore).any() else float("nan")
    gait, steady, counts = episode_gait(st, a.steady_strides)
    row["gait"], row["steady"] = gait, steady
    row["gait_counts"] = ";".join(f"{g}:{n}" for g, n in sorted(counts.items()))
    pitch = traces["body/pitch"][sel]
    row["pitch_mean"] = float(pitch.mean())
    row["pitch_amplitude"] = float(np.percentile(pitch, 95) - np.percentile(pitch, 5)) / 2
    fb = body_frequency(pitch, float(np.median(np.diff(t))))
    row["body_frequency"] = fb
    row["leg_body_ratio"] = fb / row["stride_frequency"] if np.isfinite(fb) else float("nan")
    tilts = late_stance_tilts(traces, a.late_stance, a.tilt_threshold, t_from=a.warmup)
    for name, rows in tilts.items():
        if rows:
            row[f"tilt_{name}"] = Counter(r[3] for r in rows).most_common(1)[0][0]
            row[f"pitch_{name}"] = float(np.median([r[1] for r in rows]))
            row[f"load_diff_{name}"] = float(np.median([r[2] for r in rows]))
        else:
            row[f"tilt_{name}"] = "none"
    return row


def gait_timeline(traces: dict, attrs: dict, analysis: AnalysisConfig | None = None) -> list[dict]:
    """Gait stride by stride (for ramps): start time, target speed, measured speed, lags, gait."""
    a = analysis or _analysis_config(attrs)
    time = traces["time"]
    onsets = rising_edges(traces["legs/swing"], time)
    out = []
    for s in strides(onsets, a.level_threshold, t_from=0.0):
        i0, i1 = np.searchsorted(time, [s.start, s.start + s.period])
        i1 = min(i1, len(time) - 1)
        if i1 <= i0:
            continue
        speed = (traces["body/x"][i1] - traces["body/x"][i0]) / (time[i1] - time[i0])
        out.append({"time": s.start, "speed_target": float(traces["body/speed_target"][i0]),
                    "speed": float(speed), "period": s.period, "lag1": s.lag1, "lag2": s.lag2, "gait": s.gait})
    return out


def classify_file(path: str | Path, analysis: AnalysisConfig | None = None) -> dict:
    """Read one episode file and summarize it (raises EpisodeFileError for a bad file)."""
    traces, attrs = read_episode(path)
    row = summarize(traces, attrs, analysis)
    row["file"] = str(path)
    return row
