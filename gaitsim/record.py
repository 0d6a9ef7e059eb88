"""Trace buffers and the HDF5 episode file (layout documented in docs/hdf5.md).

Files are written atomically: built in memory, written to a temporary file in the target
folder, fsynced, then renamed onto the final name (gaitsim.atomic), so a reader never sees a
half-written result and a failed write (full disk, Ctrl-C) leaves nothing behind.
"""
from __future__ import annotations

import io
import json
from pathlib import Path

import h5py
import numpy as np

from gaitsim import LEGS
from gaitsim.atomic import replacing

# name -> (per-leg?, dtype, unit, description)
TRACES = {
    "time": (False, "f8", "s", "simulation time"),
    "body/x": (False, "f8", "m", "torso centre of mass, forward position"),
    "body/z": (False, "f8", "m", "torso centre of mass, height above ground"),
    "body/pitch": (False, "f8", "rad", "torso pitch, positive nose-down (as in the paper)"),
    "body/vx": (False, "f8", "m/s", "torso forward velocity"),
    "body/speed_target": (False, "f8", "m/s", "target speed selecting the speed parameters"),
    "legs/load": (True, "f8", "N", "foot load: sum of foot-ground contact normal forces (raw), "
                  "mean over the physics steps since the previous sample"),
    "legs/load_feedback": (True, "f8", "N", "foot load as fed to the CPG (with the optional sensor noise, "
                           "after the optional low-pass), mean over the physics steps since the previous sample"),
    "legs/contact": (True, "?", "", "foot touches the ground"),
    "legs/swing": (True, "?", "", "CPG phase: swing while the flexor output y_f > 0"),
    "legs/hip_angle": (True, "f8", "rad", "hip joint angle relative to the torso, positive = leg forward"),
    "legs/length": (True, "f8", "m", "leg length, hip to foot centre"),
    "legs/hip_torque": (True, "f8", "N m", "commanded hip torque"),
    "legs/knee_force": (True, "f8", "N", "commanded knee force, positive extends"),
    "cpg/flexor": (True, "f8", "", "flexor half-centre output y_f"),
    "cpg/extensor": (True, "f8", "", "extensor half-centre output y_e"),
}


class TraceBuffer:
    """The samples of one episode: ``add`` takes one tuple per sample, a value per trace in TRACES
    order (cheaper for the episode loop than writing sixteen array rows); every CHUNK samples they
    are packed into arrays, so a long episode holds numpy's memory, not Python objects'."""

    CHUNK = 4096

    def __init__(self):
        self._rows: list[tuple] = []
        self._chunks: dict[str, list[np.ndarray]] = {k: [] for k in TRACES}

    @property
    def n(self) -> int:
        """Samples taken so far."""
        return sum(map(len, self._chunks["time"])) + len(self._rows)

    def add(self, row: tuple) -> None:
        self._rows.append(row)
        if len(self._rows) == self.CHUNK:
            self._pack()

    def _pack(self) -> None:
        rows = self._rows
        if rows and len(rows[0]) != len(TRACES):
            raise ValueError(f"a sample has {len(rows[0])} values, TRACES names {len(TRACES)}")
        for col, (k, (leg, dt, _, _)) in enumerate(TRACES.items()):
            self._chunks[k].append(np.array([row[col] for row in rows], dtype=dt).reshape((-1, 4) if leg else (-1,)))
        self._rows = []

    def arrays(self) -> dict[str, np.ndarray]:
        self._pack()
        return {k: np.concatenate(parts) for k, parts in self._chunks.items()}


class EpisodeWriteError(OSError):
    """An episode file that could not be written (folder missing or unwritable, disk full, ...)."""

    def __str__(self) -> str:
        return self.strerror or super().__str__()


def _reason(exc: OSError) -> str:
    return exc.strerror or str(exc) or type(exc).__name__


def _image(traces: dict[str, np.ndarray], attrs: dict) -> bytes:
    """The complete HDF5 file, built in memory (so a full disk cannot leave HDF5 half-closed)."""
    buf = io.BytesIO()
    with h5py.File(buf, "w") as f:
        f.attrs["format"] = "gaitsim-episode/1"
        f.attrs["legs"] = ",".join(LEGS)
        f.attrs["conventions"] = ("SI units; angles in rad; pitch positive nose-down; hip angle positive "
                                  "= leg forward of the torso normal; per-leg columns in 'legs' order")
        for k, v in attrs.items():
            f.attrs[k] = json.dumps(v) if isinstance(v, (dict, list)) else v
        for name, arr in traces.items():
            ds = f.create_dataset(name, data=arr, compression=None)
            _, _, unit, desc = TRACES.get(name, (None, None, "", ""))
            ds.attrs["unit"] = unit
            ds.attrs["description"] = desc
    return buf.getvalue()


def write_episode(path: str | Path, traces: dict[str, np.ndarray], attrs: dict) -> Path:
    """Write one episode file atomically. ``attrs`` become root attributes (dicts as JSON).

    The file is built in memory, written to a hidden temporary file in the target folder,
    fsynced and renamed onto ``path``; on any failure (or Ctrl-C) the temporary file is removed
    and nothing appears under ``path``. Raises EpisodeWriteError (an OSError) with a one-line reason.
    """
    path = Path(path)
    image = _image(traces, attrs)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        blocker = next((p for p in [path.parent, *path.parent.parents] if p.exists()), None)
        if blocker is not None and not blocker.is_dir():
            raise EpisodeWriteError(exc.errno, f"cannot create folder {path.parent}: {blocker} is a file") from None
        raise EpisodeWriteError(exc.errno, f"cannot create folder {path.parent}: {_reason(exc)}") from None
    if path.is_dir():
        raise EpisodeWriteError(21, f"cannot write {path}: it is a folder")
    try:
        with replacing(path) as tmp:
            tmp.write_bytes(image)
    except OSError as exc:
        raise EpisodeWriteError(exc.errno, f"cannot write {path}: {_reason(exc)}") from None
    return path


class EpisodeFileError(ValueError):
    """A file that is not a readable gaitsim episode."""


def stored_config(attrs: dict) -> dict:
    """The resolved config an episode file stores (its ``config`` attribute), parsed. With libyaml's
    parser where PyYAML has it: the same dict, about ten times faster (a report reads every file's
    config twice; with the pure-Python parser that was a third of a 258-episode report's time)."""
    import yaml
    return yaml.load(attrs["config"], Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))


def read_episode(path: str | Path) -> tuple[dict[str, np.ndarray], dict]:
    """(traces, attrs) of an episode file; EpisodeFileError if it is corrupt or foreign."""
    path = Path(path)
    try:
        with h5py.File(path, "r") as f:
            if f.attrs.get("format") != "gaitsim-episode/1":
                raise EpisodeFileError(f"{path}: not a gaitsim episode file (no format attribute)")
            traces = {}
            f.visititems(lambda n, o: traces.__setitem__(n, o[()]) if isinstance(o, h5py.Dataset) else None)
            attrs = {k: (v.decode() if isinstance(v, bytes) else v) for k, v in f.attrs.items()}
    except EpisodeFileError:
        raise
    except Exception as exc:  # h5py raises OSError, RuntimeError, KeyError, ... for damaged files
        reason = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise EpisodeFileError(f"{path}: cannot read as HDF5 ({reason})") from None
    missing = [k for k in TRACES if k not in traces]
    if missing:
        raise EpisodeFileError(f"{path}: missing datasets {missing}")
    n = np.shape(traces["time"])[0] if np.ndim(traces["time"]) == 1 else -1
    bad = [k for k, (per_leg, _, _, _) in TRACES.items()
           if np.shape(traces[k]) != ((n, len(LEGS)) if per_leg else (n,))]
    if n < 0 or bad:
        raise EpisodeFileError(f"{path}: datasets {bad or ['time']} do not have the documented shape")
    for k in ("physics", "versions"):
        if k in attrs:
            try:
                attrs[k] = json.loads(attrs[k])
            except (TypeError, ValueError):
                raise EpisodeFileError(f"{path}: attribute '{k}' is not valid JSON") from None
    return traces, attrs
