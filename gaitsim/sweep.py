"""Sweeps: many episodes from one sweep config, run in parallel, resumable, with a manifest.

A sweep config names a base episode config and a ``sweep`` section (format in docs/sweep.md)::

    base: trot.yaml                  # relative to this file
    duration: 8                      # any episode key beside base/sweep/report: for every episode
    sweep:
      grid: {speed: [0.5, 1.0], feedback.k2: [0, 0.08]}    # cartesian product
      zip: {seed: [0, 1], initial.vx: [0.0, 0.5]}         # varied together (equal lengths)
      set: {physics.solver_iterations: 60}                # this block only

``sweep`` may also be a list of such blocks (their union). The plain Python API::

    from gaitsim.sweep import run_sweep
    df = run_sweep("configs/sweep_example.yaml", out="results/ex", workers=2)

Each episode is resolved exactly as ``gaitsim run BASE --set KEY=VALUE ...`` would resolve it,
named ``<hash12>.h5`` after a hash of its resolved config (``EpisodeConfig.to_yaml()``, plus
the URDF file's content), and written atomically. ``manifest.csv`` lists every episode
(swept values, status, summary figures, file); it is rewritten atomically as episodes finish,
and a rerun trusts the files, not the manifest: finished episodes (status ok or fell) are
skipped, missing or failed ones run again.
"""
from __future__ import annotations

import contextlib
import difflib
import hashlib
import itertools
import json
import math
import os
import signal
import sys
import tempfile
import time
import traceback
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterable, Optional, Sequence

import yaml

from gaitsim.atomic import write_text_atomic
from gaitsim.config import (ConfigError, EpisodeConfig, _line_of, load_config, parse_override, read_yaml,
                            suggest)
from gaitsim.provenance import file_digest, source_digest

SWEEP_KEYS = ("base", "sweep", "report")
BLOCK_KEYS = ("grid", "zip", "set")
LEAF_KEYS = ("speed",)          # mapping values of these keys replace, never merge
DONE = ("ok", "fell")           # finished: skipped on a rerun
FAILED = ("diverged", "error")  # run again on a rerun
MANIFEST = "manifest.csv"
META = "sweep.json"
LOCK = ".sweep.lock"
BASE_COLUMNS = ["episode", "hash", "file", "status", "reason"]
EXECUTORS = ("process", "dask", "serial")
DASK_HINT = "pip install 'gaitsim[dask]'  (or: pip install 'dask[distributed]')"
DASK_CONNECT_TIMEOUT = "20s"


class SweepError(ConfigError):
    """A sweep that cannot run as given; the message names the file and the key."""


# --------------------------------------------------------------------------------------------
# Expansion (pure)

def _line(root: yaml.Node | None, path: Sequence) -> int | None:
    """1-based line of the YAML node at ``path`` (mapping keys / list indices), if known."""
    return _line_of(root, tuple(path))


def _where(source: str, root, path: Sequence) -> str:
    line = _line(root, path)
    return f"{source}:{line}" if line else source


def _dotted(path: Sequence) -> str:
    out = ""
    for p in path:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out


def _check_key(key: Any, source: str, root, path: Sequence) -> str:
    if not isinstance(key, str) or not key:
        raise SweepError(f"{_where(source, root, path)}: key {_dotted(path)!r}: expected a config key, got {key!r}")
    head = key.split(".")[0]
    if head not in EpisodeConfig.model_fields:
        inside = f" in '{_dotted(path[:-1])}'" if len(path) > 1 else ""
        close = difflib.get_close_matches(key, SWEEP_KEYS, n=1, cutoff=0.75) if len(path) == 1 else []
        hint = f" (did you mean '{close[0]}'?)" if close else suggest(key)
        raise SweepError(f"{_where(source, root, path)}: unknown key '{key}'{inside}{hint}")
    return key


def _values(block: dict, part: str, source: str, root, path: tuple) -> dict[str, list]:
    spec = block.get(part)
    here = path + (part,)
    if spec is None:
        return {}
    if not isinstance(spec, dict):
        raise SweepError(f"{_where(source, root, here)}: key '{_dotted(here)}': expected a mapping of "
                         f"key: [values], got {type(spec).__name__} {spec!r}")
    if not spec:
        raise SweepError(f"{_where(source, root, here)}: key '{_dotted(here)}' is empty: "
                         f"it must name at least one key with a list of values")
    out = {}
    for key, values in spec.items():
        kp = here + (key,)
        _check_key(key, source, root, kp)
        if not isinstance(values, list):
            single = "[{...}] for one mapping value" if isinstance(values, dict) else f"[{values!r}] for one value"
            raise SweepError(f"{_where(source, root, kp)}: key '{_dotted(kp)}': expected a list of values, "
                             f"got {values!r} (write {single})")
        if not values:
            raise SweepError(f"{_where(source, root, kp)}: key '{_dotted(kp)}' has an empty list: "
                             f"the sweep would have no episodes")
        out[key] = values
    return out


def _blocks(section: Any, source: str, root) -> list[tuple[tuple, dict]]:
    if isinstance(section, dict):
        return [(("sweep",), section)]
    if isinstance(section, list):
        if not section:
            raise SweepError(f"{_where(source, root, ('sweep',))}: key 'sweep' is an empty list: "
                             f"expected blocks of grid/zip/set")
        return [(("sweep", i), b) for i, b in enumerate(section)]
    raise SweepError(f"{_where(source, root, ('sweep',))}: key 'sweep': expected a mapping with grid/zip/set "
                     f"(or a list of them), got {section!r}")


def expand(section: Any, source: str = "<sweep>", root: yaml.Node | None = None) -> list[tuple[str, dict]]:
    """The episodes of a ``sweep`` section: ``[(name, {dotted key: value})]``, in order.

    A block is ``{grid: {k: [..]}, zip: {k: [..]}, set: {k: v}}`` (any of them): the
    cartesian product of the grid, times the zip rows, each with the block's ``set``
    values. A list of blocks is their union. Raises SweepError naming ``source`` and the key.
    """
    episodes = []
    for path, block in _blocks(section, source, root):
        if not isinstance(block, dict):
            raise SweepError(f"{_where(source, root, path)}: key '{_dotted(path)}': expected a mapping with "
                             f"grid/zip/set, got {block!r}")
        for k in block:
            if k not in BLOCK_KEYS:
                close = [b for b in BLOCK_KEYS if b[0] == str(k)[:1]]
                hint = f" (did you mean '{close[0]}'?)" if close else ""
                raise SweepError(f"{_where(source, root, path + (k,))}: unknown key '{_dotted(path + (k,))}'"
                                 f"{hint}; a sweep block has grid, zip and set")
        if not block:
            raise SweepError(f"{_where(source, root, path)}: key '{_dotted(path)}' is empty: "
                             f"expected grid, zip or set")
        grid = _values(block, "grid", source, root, path)
        zipped = _values(block, "zip", source, root, path)
        fixed = block.get("set") or {}
        if not isinstance(fixed, dict):
            raise SweepError(f"{_where(source, root, path + ('set',))}: key '{_dotted(path + ('set',))}': "
                             f"expected a mapping of key: value, got {fixed!r}")
        for key in fixed:
            _check_key(key, source, root, path + ("set", key))
        fixed = dict(kv for key, value in fixed.items() for kv in _flatten(key, value))
        lengths = {k: len(v) for k, v in zipped.items()}
        if len(set(lengths.values())) > 1:
            shown = ", ".join(f"{k}: {n}" for k, n in lengths.items())
            raise SweepError(f"{_where(source, root, path + ('zip',))}: key '{_dotted(path + ('zip',))}': "
                             f"the lists must have equal lengths, got {shown}")
        seen: dict[str, str] = {}
        for part, keys in (("grid", grid), ("zip", zipped), ("set", fixed)):
            for k in keys:
                if k in seen:
                    raise SweepError(f"{_where(source, root, path + (part, k))}: key '{k}' is in both "
                                     f"{_dotted(path + (seen[k],))} and {_dotted(path + (part,))}")
                seen[k] = part
        n_zip = next(iter(lengths.values()), 1)
        zip_rows = [{k: v[i] for k, v in zipped.items()} for i in range(n_zip)]
        for combo in itertools.product(*grid.values()):
            for zrow in zip_rows:
                values = dict(zip(grid.keys(), combo)) | zrow | dict(fixed)
                episodes.append((episode_name(values), values))
    return episodes


def _fmt(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v)
    if isinstance(v, dict):
        return "{" + ",".join(f"{k}:{_fmt(x)}" for k, x in v.items()) + "}"
    if isinstance(v, (list, tuple)):
        return "[" + ",".join(_fmt(x) for x in v) + "]"
    return "null" if v is None else str(v)


def episode_name(values: dict) -> str:
    """A readable episode name from its swept values: ``speed=1.1,feedback.k2=0.08,seed=1``."""
    return ",".join(f"{k}={_fmt(v)}" for k, v in values.items()) or "base"


def _yaml_text(v: Any) -> str:
    """``v`` as YAML flow text that reads back to exactly ``v`` (floats keep every digit)."""
    def enc(x):
        if x is None:
            return "null"
        if isinstance(x, bool):
            return "true" if x else "false"
        if isinstance(x, int):
            return str(x)
        if isinstance(x, float):
            if math.isnan(x):
                return ".nan"
            if math.isinf(x):
                return ".inf" if x > 0 else "-.inf"
            s = repr(x)
            if "e" in s:  # PyYAML reads 1e-05 as a string: give the mantissa a dot
                m, e = s.split("e")
                s = f"{m if '.' in m else m + '.0'}e{e if e[0] in '+-' else '+' + e}"
            return s
        if isinstance(x, str):
            return json.dumps(x)
        if isinstance(x, dict):
            return "{" + ", ".join(f"{enc(str(k))}: {enc(w)}" for k, w in x.items()) + "}"
        if isinstance(x, (list, tuple)):
            return "[" + ", ".join(enc(w) for w in x) + "]"
        return json.dumps(x)

    text = enc(v)
    if yaml.safe_load(text) != v and v == v:
        text = yaml.safe_dump(v, default_flow_style=True, width=1 << 30).strip().removesuffix("...").strip()
    return text


def _flatten(key: str, value: Any) -> list[tuple[str, Any]]:
    """A mapping value of a section key becomes one override per leaf (it merges, not replaces)."""
    if isinstance(value, dict) and value and key.split(".")[-1] not in LEAF_KEYS and key not in LEAF_KEYS:
        out = []
        for k, v in value.items():
            out += _flatten(f"{key}.{k}", v)
        return out
    return [(key, value)]


def config_hash(cfg: EpisodeConfig) -> str:
    """First 12 hex digits of the SHA-256 of the resolved config and the model it loads.

    That is ``cfg.to_yaml()`` with the URDF named by its file name, plus the SHA-256 of the URDF
    file's bytes, so an edited model file is a new episode, not a finished one.
    """
    urdf = cfg.urdf_path()
    # The URDF enters by content, not by where the checkout happens to be: the same sweep in
    # another folder (or on another machine) has the same episode names.
    portable = cfg.model_copy(update={"model": cfg.model.model_copy(update={"urdf": urdf.name})})
    h = hashlib.sha256(portable.to_yaml().encode())
    h.update(b"\n# urdf sha256: " + file_digest(urdf).encode())
    return h.hexdigest()[:12]


# --------------------------------------------------------------------------------------------
# Loading a sweep: every episode resolved (and validated) before anything runs

@dataclass(frozen=True)
class Episode:
    name: str
    values: dict            # swept (and block `set`) values, dotted key -> value
    config: EpisodeConfig   # resolved
    hash: str
    overrides: tuple = ()   # the KEY=VALUE texts laid over the base, in order

    @property
    def file(self) -> str:
        return f"{self.hash}.h5"


@dataclass
class Sweep:
    path: Path
    base: Optional[Path]
    episodes: list[Episode]
    swept_keys: list[str]
    report: Optional[str] = None
    warnings: list[str] = field(default_factory=list)

    @property
    def name(self) -> str:
        return self.path.stem

    def default_out(self) -> Path:
        return Path("results") / self.name


def load_sweep(path: str | Path, overrides: Iterable[str] = ()) -> Sweep:
    """Read a sweep config and resolve every episode. Raises SweepError / ConfigError (exit 2)."""
    path = Path(path)
    data, root = read_yaml(path)
    src = str(path)
    here = path.resolve().parent
    for key in data:
        if key not in SWEEP_KEYS:
            _check_key(key, src, root, (key,))
    if "sweep" not in data:
        raise SweepError(f"{src}: no 'sweep' section: a sweep config needs sweep: {{grid: ...}} "
                         f"(for one episode use `gaitsim run`)")
    report = data.get("report")
    if report is not None and (not isinstance(report, str) or not report):
        raise SweepError(f"{_where(src, root, ('report',))}: key 'report': expected a report name (text), "
                         f"got {report!r}")
    base = data.get("base")
    base_path = None
    if base is not None:
        if not isinstance(base, str) or not base:
            raise SweepError(f"{_where(src, root, ('base',))}: key 'base': expected the path of an episode "
                             f"config, got {base!r}")
        base_path = Path(base) if Path(base).is_absolute() else here / base
        if not base_path.is_file():
            raise SweepError(f"{_where(src, root, ('base',))}: key 'base': {base_path} does not exist")
    cli = list(overrides)
    for t in cli:  # syntax and key check up front
        k, _ = parse_override(t)
        if k.split(".")[0] not in EpisodeConfig.model_fields:
            raise SweepError(f"--set {t!r}: unknown key '{k}'{suggest(k)}")

    origin: dict[str, str] = {}   # override text -> where it came from (for messages)

    def texts(pairs, where_of):
        out = []
        for key, value in pairs:
            for k, v in _flatten(key, value):
                if k == "model.urdf" and isinstance(v, str) and not Path(v).is_absolute():
                    v = str((here / v).resolve())   # relative to the sweep file
                t = f"{k}={_yaml_text(v)}"
                origin.setdefault(t, where_of(key))
                out.append(t)
        return out

    common = []
    for key, value in data.items():
        if key not in SWEEP_KEYS:
            common += texts([(key, value)], lambda k: _where(src, root, (k,)))
    expanded = expand(data["sweep"], src, root)
    with _yaml_cache():
        return _resolve(path, src, root, here, base_path, common, cli, expanded, report, texts, origin)


def _resolve(path, src, root, here, base_path, common, cli, expanded, report, texts, origin) -> Sweep:
    swept: list[str] = []
    episodes, by_hash, messages = [], {}, []
    for name, values in expanded:
        for k in values:
            if k not in swept:
                swept.append(k)
        ov = tuple(common + texts(values.items(), lambda k: _where_in_sweep(src, root, k)) + cli)
        try:
            cfg = load_config(base_path, list(ov)) if base_path else _config_without_base(ov, here)
        except ConfigError as exc:
            msg = str(exc)
            for t, where in origin.items():
                msg = msg.replace(f"--set {t!r}", where)
            if not msg.startswith((src, "--set")):
                msg = f"{src}: {msg}"
            raise SweepError(f"{msg}{chr(10) if chr(10) in msg else ' '}(episode {name})") from None
        ep = Episode(name, values, cfg, config_hash(cfg), ov)
        if ep.hash in by_hash:
            messages.append(f"{src}: episode {name} resolves to the same config as {by_hash[ep.hash].name}; "
                            f"it runs once")
            continue
        by_hash[ep.hash] = ep
        episodes.append(ep)
    return Sweep(path, base_path, episodes, swept, report, messages)


@contextlib.contextmanager
def _yaml_cache():
    """Parse each YAML file once while a sweep's episodes are resolved (not once per episode).

    ``load_config`` reads the base file (and its ``base:`` chain) for every episode; YAML
    parsing is most of that time. Within this block gaitsim.config.read_yaml answers from a
    cache keyed by file, mtime and size, with a fresh copy of the data each time.
    """
    import copy
    import gaitsim.config as config
    real = config.read_yaml
    cache: dict = {}

    def cached(path):
        try:
            st = Path(path).stat()
            key = (str(Path(path).resolve()), st.st_mtime_ns, st.st_size)
        except OSError:
            return real(path)
        if key not in cache:
            cache[key] = real(path)
        data, root = cache[key]
        return copy.deepcopy(data), root

    config.read_yaml = cached
    try:
        yield
    finally:
        config.read_yaml = real


def _where_in_sweep(src: str, root, key: str) -> str:
    """``file:line`` of the first ``key`` inside the sweep section (where a value was swept)."""
    def find(node):
        if isinstance(node, yaml.MappingNode):
            for k, v in node.value:
                if k.value == key:
                    return k.start_mark.line + 1
                found = find(v)
                if found:
                    return found
        elif isinstance(node, yaml.SequenceNode):
            for item in node.value:
                found = find(item)
                if found:
                    return found
        return None
    sweep_node = None
    if isinstance(root, yaml.MappingNode):
        sweep_node = next((v for k, v in root.value if k.value == "sweep"), None)
    line = find(sweep_node)
    return f"{src}:{line}" if line else src


def _config_without_base(overrides: Sequence[str], here: Path) -> EpisodeConfig:
    from gaitsim.config import config_from_dict
    return config_from_dict({}, "<defaults>", here, list(overrides))


# --------------------------------------------------------------------------------------------
# Files: the episode check, the manifest, the lock

def _file_state(path: str | Path) -> tuple[Optional[str], Optional[str]]:
    """(status, source_sha256) of a complete episode file, read in one open; (None, None) if missing,
    unreadable or incomplete, and source None for a file written before files carried it."""
    import h5py
    from gaitsim.record import TRACES
    try:
        with h5py.File(path, "r") as f:
            if f.attrs.get("format") != "gaitsim-episode/1" or any(k not in f for k in TRACES):
                return None, None
            s, v = f.attrs.get("status"), f.attrs.get("versions")
    except (OSError, KeyError, ValueError):
        return None, None
    status = s.decode() if isinstance(s, bytes) else (str(s) if s is not None else None)
    try:
        source = json.loads(v.decode() if isinstance(v, bytes) else v).get("source_sha256")
    except (TypeError, ValueError, AttributeError):
        source = None
    return status, source


def episode_file_status(path: str | Path) -> Optional[str]:
    """The status attribute of a complete episode file, or None if missing or unreadable."""
    return _file_state(path)[0]


def _finished(path: Path) -> tuple[Optional[str], bool]:
    """(status of the file or None, whether it is finished by the current code). A finished file
    made by other code (another ``source_sha256``, or none recorded) is stale: its traces may not be
    what this code gives, so a sweep runs it again rather than mixing it into the results."""
    st, source = _file_state(path) if path.exists() else (None, None)
    return st, st in DONE and source == source_digest()


def write_manifest(df, out: str | Path) -> Path:
    """Write ``out/manifest.csv`` atomically (temporary file, then rename)."""
    path = Path(out) / MANIFEST
    write_text_atomic(path, df.to_csv(index=False))
    return path


def read_manifest(out: str | Path):
    """``out/manifest.csv`` as a DataFrame (empty if there is none)."""
    import pandas as pd
    path = Path(out) / MANIFEST
    if not path.exists():
        return pd.DataFrame(columns=BASE_COLUMNS)
    return pd.read_csv(path, dtype={"hash": str, "file": str}, keep_default_na=True)


@contextlib.contextmanager
def _locked(out: Path):
    """Only one sweep writes into a folder at a time (the lock dies with its process)."""
    try:
        import fcntl
    except ImportError:  # pragma: no cover - not POSIX
        yield
        return
    fd = os.open(out / LOCK, os.O_RDWR | os.O_CREAT, 0o644)
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            other = os.pread(fd, 32, 0).decode(errors="replace").strip()
            raise SweepError(f"{out}: another sweep (pid {other or '?'}) is writing to this folder") from None
        os.ftruncate(fd, 0)
        os.pwrite(fd, str(os.getpid()).encode(), 0)
        yield
    finally:
        os.close(fd)


def _remove_stale_temporaries(out: Path) -> int:
    n = 0
    for p in out.glob(".*.tmp"):
        with contextlib.suppress(OSError):
            p.unlink()
            n += 1
    return n


# --------------------------------------------------------------------------------------------
# Planning

@dataclass
class PlanItem:
    episode: Episode
    state: str                  # done | todo
    file_status: Optional[str]  # status of the existing file, if any


def plan_sweep(sweep: Sweep | str | Path, out: str | Path | None = None, overrides: Iterable[str] = (),
               force: bool = False) -> tuple[Sweep, Path, list[PlanItem]]:
    """What a run would do: each episode ``done`` (a finished file exists) or ``todo``."""
    if not isinstance(sweep, Sweep):
        sweep = load_sweep(sweep, overrides)
    out = Path(out) if out is not None else sweep.default_out()
    items = []
    for ep in sweep.episodes:
        st, current = _finished(out / ep.file)
        done = current and not force
        items.append(PlanItem(ep, "done" if done else "todo", f"{st}, by other code" if st in DONE and not current
                              else st))
    return sweep, out, items


# --------------------------------------------------------------------------------------------
# Running one episode (in a worker process, a dask worker, or here)

_STOP = None        # multiprocessing Event set by the parent on Ctrl-C
_PARENT = None      # the worker's parent pid at start; a change means the parent died


def _init_worker(stop_event, lifeline) -> None:
    """Worker set-up: Ctrl-C is the parent's business; die at once when the parent dies.

    ``lifeline`` is the read end of a pipe whose only write end the parent holds: it reads
    EOF when the parent is gone, even after SIGKILL (a forkserver parent would outlive it).
    """
    global _STOP, _PARENT
    import threading
    _STOP, _PARENT = stop_event, os.getppid()
    signal.signal(signal.SIGINT, signal.SIG_IGN)

    def watch():
        try:
            lifeline.recv_bytes()
        except (EOFError, OSError):
            pass
        os._exit(1)   # a half-written temporary file is removed by the next run
    threading.Thread(target=watch, name="gaitsim-lifeline", daemon=True).start()
    if sys.platform.startswith("linux"):  # and with the direct parent, on Linux
        with contextlib.suppress(Exception):
            import ctypes
            ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
            if os.getppid() != _PARENT:
                os._exit(1)


def _should_stop() -> bool:
    return (_STOP is not None and _STOP.is_set()) or (_PARENT is not None and os.getppid() != _PARENT)


def _summary(traces: dict, attrs: dict) -> tuple[dict, str]:
    from gaitsim.analysis import summarize
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            import numpy as np
            with np.errstate(all="ignore"):
                return summarize(traces, attrs), ""
    except Exception as exc:  # the file is still good; the figures are missing
        return {}, f"analysis failed: {type(exc).__name__}: {exc}"


def run_one(cfg: EpisodeConfig, path: str | Path | None, stop: Callable[[], bool] | None = None) -> dict:
    """Run one episode; write it to ``path`` (atomically) or, with ``path=None``, return its traces.

    Never raises for a failed episode: the outcome dict says ``status`` (ok, fell, diverged,
    interrupted or error) and ``reason``; plus ``summary``, ``wall_time`` and ``write_time``.
    """
    from gaitsim.episode import run_episode
    out = {"status": "error", "reason": "", "summary": {}, "wall_time": float("nan"),
           "write_time": float("nan"), "steps": 0, "written": False}
    try:
        result = run_episode(cfg, stop=stop)
    except Exception as exc:
        out["reason"] = f"{type(exc).__name__}: {exc}".splitlines()[0][:500]
        out["traceback"] = traceback.format_exc()
        return out
    out.update(status=result.status, reason=result.reason, wall_time=result.wall_time, steps=result.steps)
    if result.status == "interrupted":
        return out
    attrs = result.attrs()
    if path is not None:
        from gaitsim.record import write_episode
        t0 = time.perf_counter()
        try:
            write_episode(path, result.traces, attrs)   # = result.save(path), attrs computed once
        except Exception as exc:
            out.update(status="error", reason=f"cannot write {path}: {exc}")
            return out
        out["write_time"] = time.perf_counter() - t0
        out["written"] = True
    else:
        out["traces"], out["attrs"] = result.traces, attrs
    out["summary"], note = _summary(result.traces, attrs)
    if note:
        out["reason"] = "; ".join(r for r in (out["reason"], note) if r)
    return out


def _process_job(cfg: EpisodeConfig, path: str) -> dict:
    return run_one(cfg, path, _should_stop)


def _remote_job(cfg: EpisodeConfig, urdf_text: Optional[str]) -> dict:
    """On a dask worker: no shared filesystem, so the URDF travels as text and the traces come back.

    The worker's own copy (same path, or its bundled model) is used only if it has the same text.
    """
    if urdf_text is not None:
        local = cfg.urdf_path()
        if not (local.is_file() and local.read_text() == urdf_text):
            with tempfile.TemporaryDirectory(prefix="gaitsim-") as d:
                copy = Path(d) / local.name
                copy.write_text(urdf_text)
                moved = cfg.model_copy(deep=True)
                moved.model.urdf = str(copy)
                outcome = run_one(moved, None)
            if "attrs" in outcome:  # the file records the client's config, not the worker's temp path
                outcome["attrs"]["config"] = cfg.to_yaml()
                outcome["attrs"]["name"] = cfg.name
            return outcome
    return run_one(cfg, None)


# --------------------------------------------------------------------------------------------
# Executors: each calls ``done(episode, outcome)`` as episodes finish

def _mp_context():
    import multiprocessing as mp
    if "forkserver" in mp.get_all_start_methods():
        ctx = mp.get_context("forkserver")
        ctx.set_forkserver_preload(["gaitsim.sweep", "gaitsim.episode", "gaitsim.analysis"])
        return ctx
    return mp.get_context("spawn")


@contextlib.contextmanager
def _workers_import_like_us():
    """Workers import gaitsim from where this process did, not from the working directory.

    The forkserver starts as ``python -c ...``, which puts its working directory first on sys.path,
    and CPython (3.11) does not apply the parent's sys.path it is handed: run from a checkout after
    ``pip install .``, the workers would run the checkout's gaitsim and this process the installed
    one (different code making the traces than the code that checks them; see provenance.py).
    PYTHONSAFEPATH (Python 3.11+) drops the working directory, PYTHONPATH hands over our sys.path in
    its order. Only the launch of the forkserver reads them; they are restored at once.
    """
    keys = ("PYTHONSAFEPATH", "PYTHONPATH")
    saved = {k: os.environ.get(k) for k in keys}
    os.environ["PYTHONSAFEPATH"] = "1"
    os.environ["PYTHONPATH"] = os.pathsep.join(p or os.getcwd() for p in sys.path)
    try:
        yield
    finally:
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


@contextlib.contextmanager
def _importable_main():
    """Start workers without re-importing ``__main__`` (they only run gaitsim.sweep functions).

    multiprocessing re-runs the main script (or module) in every spawned/forkserver worker; an
    unguarded script would start its sweep again there, ``python -`` has no file to run.
    """
    main = sys.modules.get("__main__")
    saved = {k: main.__dict__[k] for k in ("__file__", "__spec__") if main is not None and k in main.__dict__}
    for k in saved:
        if k == "__file__":
            del main.__file__
        else:
            main.__spec__ = None
    try:
        yield
    finally:
        for k, v in saved.items():
            setattr(main, k, v)


@contextlib.contextmanager
def process_pool(workers: int):
    """A local pool of ``workers`` processes started as the sweep's are (forkserver, gaitsim
    imported from where this process imports it, ``__main__`` not re-run); for other per-file
    work such as the report's reading of the episode files."""
    from concurrent.futures import ProcessPoolExecutor
    with _importable_main(), _workers_import_like_us(), \
            ProcessPoolExecutor(max_workers=workers, mp_context=_mp_context()) as pool:
        yield pool


class _CtrlC:
    """Ctrl-C during a sweep: remember it, tell running episodes to stop, raise KeyboardInterrupt.

    The default handler only raises; CPython drops that exception when the signal is handled
    while a finalizer (``__del__``, a weakref callback) runs in the main thread ("Exception
    ignored in ..."), and the sweep would go on as if no Ctrl-C had come. Here the request is
    kept in ``requested`` and the stop callbacks have run before anything is raised, so the
    sweep stops either way and ``_run_sweep`` raises again once the executor has returned.
    """

    def __init__(self):
        self.requested = False
        self.on_request: list[Callable[[], None]] = []

    def __call__(self, signum, frame):
        self.requested = True
        for f in self.on_request:
            with contextlib.suppress(Exception):
                f()
        raise KeyboardInterrupt

    @contextlib.contextmanager
    def installed(self):
        """Handle SIGINT and SIGTERM while inside, each if this is the main thread and no one else handles it.

        SIGTERM (``kill``, a batch scheduler's cancel) stops the sweep as Ctrl-C does. It is taken here and not
        forwarded as a SIGINT, because a job started in the background (``gaitsim sweep ... &``, nohup) runs with
        SIGINT ignored: a forwarded SIGINT was dropped there and the sweep ran on."""
        import threading
        if threading.current_thread() is not threading.main_thread():
            yield self
            return
        defaults = {signal.SIGINT: signal.default_int_handler, signal.SIGTERM: signal.SIG_DFL}
        taken = [sig for sig, default in defaults.items() if signal.getsignal(sig) is default]
        for sig in taken:
            signal.signal(sig, self)
        try:
            yield self
        finally:
            for sig in taken:
                signal.signal(sig, defaults[sig])


def _run_serial(todo: list[Episode], out: Path, done, ctrl_c: Optional[_CtrlC] = None, **_) -> None:
    stop = (lambda: ctrl_c.requested) if ctrl_c is not None else None   # a Ctrl-C whose exception was lost
    for ep in todo:
        if stop is not None and stop():
            raise KeyboardInterrupt
        done(ep, None, "running")
        done(ep, run_one(ep.config, out / ep.file, stop), "finished")


def _run_processes(todo: list[Episode], out: Path, done, workers: int, ctrl_c: Optional[_CtrlC] = None,
                   **_) -> None:
    from concurrent.futures import ProcessPoolExecutor, as_completed
    from concurrent.futures.process import BrokenProcessPool
    ctx = _mp_context()
    stop = ctx.Event()
    if ctrl_c is not None:
        ctrl_c.on_request.append(stop.set)   # running episodes end within 1000 steps, unwritten
    lifeline, keep_alive = ctx.Pipe(duplex=False)   # workers get the read end only
    pool = ProcessPoolExecutor(max_workers=workers, mp_context=ctx, initializer=_init_worker,
                               initargs=(stop, lifeline))
    futures, handled = {}, set()

    def handle(fut):
        if fut in handled or fut.cancelled():
            return
        handled.add(fut)
        ep = futures[fut]
        try:
            outcome = fut.result()
        except BrokenProcessPool:
            outcome = {"status": "error", "reason": "worker process died (crash or killed)"}
        except Exception as exc:  # pickling problems and the like
            outcome = {"status": "error", "reason": f"{type(exc).__name__}: {exc}"}
        done(ep, outcome, "finished")

    try:
        with _importable_main(), _workers_import_like_us():   # the workers start during the first submits
            for ep in todo:
                futures[pool.submit(_process_job, ep.config, str(out / ep.file))] = ep
        done(None, None, "submitted")
        for fut in as_completed(futures):
            handle(fut)
    except KeyboardInterrupt:
        stop.set()  # running episodes end within 1000 steps, unwritten
        for fut in futures:
            fut.cancel()
        try:
            for fut in as_completed([f for f in futures if not f.cancelled()]):
                handle(fut)
        except KeyboardInterrupt:  # a second Ctrl-C: do not wait
            for p in list(getattr(pool, "_processes", {}).values()):
                with contextlib.suppress(Exception):
                    p.kill()
        raise
    finally:
        pool.shutdown(wait=True, cancel_futures=True)
        keep_alive.close()
        lifeline.close()


def _import_distributed():
    try:
        import distributed
    except ImportError:
        raise SweepError(f"--executor dask needs dask.distributed, which is not installed: {DASK_HINT}") from None
    return distributed


def _dask_connect(scheduler):
    """(client, owned): a Client for ``scheduler`` (an address, a cluster, or a Client)."""
    distributed = _import_distributed()
    if scheduler is None:
        raise SweepError("--executor dask needs --scheduler ADDRESS of a running Dask scheduler "
                         "(e.g. tcp://10.0.0.5:8786)")
    if isinstance(scheduler, distributed.Client):
        return scheduler, False
    try:
        return distributed.Client(scheduler, timeout=DASK_CONNECT_TIMEOUT), True
    except Exception as exc:
        raise SweepError(f"--scheduler {scheduler}: cannot connect to the Dask scheduler ({exc})") from None


def _run_dask(todo: list[Episode], out: Path, done, client=None, **_) -> None:
    from gaitsim.record import write_episode
    distributed = _import_distributed()
    urdf_cache: dict[str, str] = {}

    def urdf_text(cfg):
        path = str(cfg.urdf_path())
        if path not in urdf_cache:
            urdf_cache[path] = Path(path).read_text()
        return urdf_cache[path]

    futures = {}
    try:
        for ep in todo:
            fut = client.submit(_remote_job, ep.config, urdf_text(ep.config), pure=False,
                                key=f"gaitsim-episode-{ep.hash}-{os.urandom(4).hex()}")
            futures[fut] = ep
        done(None, {"workers": _dask_slots(client)}, "submitted")
        for fut in distributed.as_completed(futures):
            ep = futures[fut]
            try:
                outcome = fut.result()
            except Exception as exc:
                outcome = {"status": "error", "reason": f"{type(exc).__name__}: {exc}"}
            fut.release()
            traces, attrs = outcome.pop("traces", None), outcome.pop("attrs", None)
            if traces is not None:
                t0 = time.perf_counter()
                try:
                    write_episode(out / ep.file, traces, attrs)
                    outcome["written"] = True
                    outcome["write_time"] = time.perf_counter() - t0
                except OSError as exc:
                    outcome.update(status="error", reason=f"cannot write {out / ep.file}: {exc}")
            done(ep, outcome, "finished")
    except KeyboardInterrupt:
        with contextlib.suppress(Exception):
            client.cancel(list(futures))
        raise
    finally:
        futures.clear()


def _dask_slots(client) -> int:
    try:
        return sum(w.get("nthreads", 1) for w in client.scheduler_info()["workers"].values()) or 1
    except Exception:
        return 1


# --------------------------------------------------------------------------------------------
# Manifest rows

def _cell(v: Any) -> Any:
    return json.dumps(v) if isinstance(v, (dict, list, tuple)) else v


def _row(ep: Episode, swept: list[str], status: str, reason: str, file: str, summary: dict, extra: dict) -> dict:
    row = {"episode": ep.name, "hash": ep.hash, "file": file, "status": status, "reason": reason or ""}
    for k in swept:
        row[k] = _cell(ep.values[k]) if k in ep.values else None
    row.update(extra)
    for k, v in summary.items():
        if k in ("name", "status", "file") or (k == "seed" and k in swept):
            continue
        row[k if k not in row else f"measured_{k}"] = v
    return row


def _row_from_file(ep: Episode, swept: list[str], path: Path, old: Optional[dict], reserved: set,
                   status: str) -> dict:
    """The manifest row of a finished file (``status`` as read from it): the old row's figures if it
    matches, else read the file."""
    if old is not None and old.get("status") == status and old.get("file") == ep.file:
        figures = {k: v for k, v in old.items() if k not in reserved}
        reason = old.get("reason") if isinstance(old.get("reason"), str) else ""
        return _row(ep, swept, status, reason, ep.file, {}, {}) | figures
    from gaitsim.record import read_episode
    try:
        traces, attrs = read_episode(path)
    except Exception as exc:
        return _row(ep, swept, "error", f"unreadable file: {exc}", "", {}, {})
    summary, note = _summary(traces, attrs)
    return _row(ep, swept, status, "; ".join(r for r in (attrs.get("reason", ""), note) if r), ep.file, summary,
                {"wall_time": float(attrs.get("wall_time", float("nan")))})


def _frame(rows: dict[str, dict]):
    import pandas as pd
    cols: list[str] = []
    for r in rows.values():
        for k in r:
            if k not in cols:
                cols.append(k)
    return pd.DataFrame(list(rows.values()), columns=cols)


# --------------------------------------------------------------------------------------------
# Progress (rich)

class _Progress:
    """Episodes done, running, failed, ETA. Quiet when ``enabled`` is False."""

    def __init__(self, enabled: bool, label: str, total: int, skipped: int, workers: int):
        self.enabled, self.total, self.workers = enabled, total, workers
        self.finished = self.failed = self.started = 0
        self.bar = None
        if enabled:
            from rich.console import Console
            from rich.progress import (BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn,
                                       TimeRemainingColumn)
            self.bar = Progress(TextColumn("[bold]{task.description}"), BarColumn(), MofNCompleteColumn(),
                                TextColumn("running {task.fields[running]}"),
                                TextColumn("failed {task.fields[failed]}"), TimeElapsedColumn(),
                                TextColumn("ETA"), TimeRemainingColumn(),
                                console=Console(stderr=True), transient=False)
            done_note = f" ({skipped} already done)" if skipped else ""
            self.task = self.bar.add_task(f"{label}{done_note}", total=total, running=0, failed=0)

    def __enter__(self):
        if self.bar is not None:
            self.bar.start()
        return self

    def __exit__(self, *exc):
        if self.bar is not None:
            self.bar.stop()

    def running(self) -> int:
        return max(0, min(self.workers, self.started - self.finished))

    def update(self, event: str, failed: bool = False) -> None:
        if event == "running":
            self.started += 1
        elif event == "submitted":
            self.started = self.total
        elif event == "finished":
            self.finished += 1
            self.failed += bool(failed)
        if self.bar is not None:
            self.bar.update(self.task, completed=self.finished, running=self.running(), failed=self.failed)


# --------------------------------------------------------------------------------------------
# The sweep

def _default_workers() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover
        return os.cpu_count() or 1


def _warn(message: str) -> None:
    print(f"warning: {message}", file=sys.stderr)


def check_executor(executor: str = "process", workers: int | None = None, scheduler: Any = None) -> None:
    """Raise SweepError for executor options ``run_sweep`` would refuse (a dry run checks them too)."""
    if executor not in EXECUTORS:
        raise SweepError(f"--executor {executor!r}: expected one of {', '.join(EXECUTORS)}")
    if workers is not None and (not isinstance(workers, int) or workers < 1):
        raise SweepError(f"--workers {workers!r}: expected a whole number >= 1")
    if executor == "dask":
        _import_distributed()
        if scheduler is None:
            raise SweepError("--executor dask needs --scheduler ADDRESS of a running Dask scheduler "
                             "(e.g. tcp://10.0.0.5:8786)")


def run_sweep(path: str | Path | Sweep, out: str | Path | None = None, workers: int | None = None,
              overrides: Iterable[str] = (), force: bool = False, executor: str = "process",
              scheduler: Any = None, progress: bool = True, log: Callable[[str], None] | None = None):
    """Run a sweep; return its manifest (a DataFrame, as written to ``out/manifest.csv``).

    ``out`` defaults to ``results/<sweep file stem>/``. Finished episodes are skipped unless
    ``force``. ``executor``: ``process`` (a local pool of ``workers`` processes, default the
    CPU count), ``dask`` (``scheduler`` = address of a running scheduler, or a Client), or
    ``serial`` (in this process). Ctrl-C stops running episodes, writes the manifest and
    re-raises KeyboardInterrupt; the next run resumes. ``df.attrs['sweep']`` holds counts.
    """
    log = log or _warn
    check_executor(executor, workers, scheduler)
    sweep = path if isinstance(path, Sweep) else load_sweep(path, overrides)
    client, owned = _dask_connect(scheduler) if executor == "dask" else (None, False)
    try:
        return _run_sweep(sweep, out, workers, force, executor, client, progress, log)
    finally:
        if owned:
            with contextlib.suppress(Exception):
                client.close()


def _run_sweep(sweep: Sweep, out, workers, force, executor, client, progress, log):
    for m in sweep.warnings:
        log(m)
    out = Path(out) if out is not None else sweep.default_out()
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise SweepError(f"--out {out}: cannot create the folder ({exc.strerror})") from None
    swept = sweep.swept_keys
    with _locked(out):
        _remove_stale_temporaries(out)
        old_swept = _read_meta(out).get("swept_keys")
        write_text_atomic(out / META, json.dumps({
            "config": str(sweep.path.resolve()), "base": str(sweep.base) if sweep.base else None,
            "swept_keys": swept, "episodes": len(sweep.episodes), "report": sweep.report}, indent=1) + "\n")
        old_rows = {}
        try:
            old = read_manifest(out)
            if old_swept == swept:  # same columns: the old figures can be reused
                # empty cells are kept: a column every finished row leaves empty (a figure no episode could
                # measure) is still a column of the resumed manifest, as of the first run's
                old_rows = {str(r["hash"]): r for r in old.to_dict("records")}
        except Exception as exc:
            log(f"{out / MANIFEST}: unreadable ({exc}); rebuilding it from the episode files")
        reserved = set(BASE_COLUMNS) | set(swept)

        rows: dict[str, dict] = {}
        todo: list[Episode] = []
        stale = 0
        for ep in sweep.episodes:
            fpath = out / ep.file
            st, current = _finished(fpath)
            if st is not None:
                rows[ep.hash] = _row_from_file(ep, swept, fpath, old_rows.get(ep.hash), reserved, st)
            else:
                rows[ep.hash] = _row(ep, swept, "pending", "", "", {}, {})
            if not current or force:
                todo.append(ep)
                stale += st in DONE and not current and not force
        if stale:
            log(f"{out}: {stale} finished episode file(s) were made by other gaitsim code (source_sha256 "
                "differs or is missing): running them again")
        # longest first: the last episodes a pool hands out are then short ones, and no worker waits
        # alone on a 73 s ramp at the end (the order of the manifest stays that of the grid)
        todo.sort(key=lambda ep: -ep.config.duration)
        skipped = len(sweep.episodes) - len(todo)
        n_workers = 1 if executor == "serial" else min(workers or _default_workers(), max(1, len(todo)))
        write_manifest(_frame(rows), out)
        stats = {"episodes": len(sweep.episodes), "ran": 0, "skipped": skipped, "failed": 0,
                 "interrupted": False, "workers": n_workers, "executor": executor, "out": str(out)}
        last_write = [time.monotonic()]

        prog = _Progress(progress and bool(todo), f"sweep {sweep.name}", len(todo), skipped, n_workers)

        def done(ep: Optional[Episode], outcome: Optional[dict], event: str) -> None:
            if event == "submitted" and outcome and "workers" in outcome:
                prog.workers = outcome["workers"]
            if ep is None or outcome is None:
                prog.update(event)
                return
            status = outcome.get("status", "error")
            if status == "interrupted" or status == "cancelled":
                if not rows[ep.hash].get("file"):
                    rows[ep.hash] = _row(ep, swept, "interrupted", outcome.get("reason", ""), "", {}, {})
                prog.update(event)
                return
            stats["ran"] += 1
            failed = status not in DONE
            stats["failed"] += failed
            written = bool(outcome.get("written"))
            if not written and rows[ep.hash].get("file"):
                # the rerun failed, but the file of an earlier run (same config) is still there
                r = dict(rows[ep.hash])
                r["reason"] = f"rerun failed ({status}: {outcome.get('reason', '')}); kept the earlier file"
                rows[ep.hash] = r
                prog.update(event, failed)
                return
            extra = {"wall_time": outcome.get("wall_time", float("nan")),
                     "write_time": outcome.get("write_time", float("nan"))}
            rows[ep.hash] = _row(ep, swept, status, outcome.get("reason", ""), ep.file if written else "",
                                 outcome.get("summary") or {}, extra)
            prog.update(event, failed)
            now = time.monotonic()
            if now - last_write[0] >= 0.5:
                write_manifest(_frame(rows), out)
                last_write[0] = now

        run = {"serial": _run_serial, "process": _run_processes, "dask": _run_dask}[executor]
        try:
            with prog, _CtrlC().installed() as ctrl_c:
                if todo:
                    run(todo, out, done, workers=n_workers, client=client, ctrl_c=ctrl_c)
                if ctrl_c.requested:   # a Ctrl-C whose KeyboardInterrupt was lost on the way
                    raise KeyboardInterrupt
        except KeyboardInterrupt:
            stats["interrupted"] = True
            write_manifest(_frame(rows), out)
            raise
        df = _frame(rows)
        write_manifest(df, out)
    df = read_manifest(out)
    df.attrs["sweep"] = stats
    if sweep.report:
        # the report reads the episode files in as many processes as the sweep may run episodes in
        readers = 1 if executor == "serial" else (workers or _default_workers())
        stats["report"] = _build_report(sweep.report, out, log, readers)
    return df


def _isnan(v) -> bool:
    return isinstance(v, float) and math.isnan(v)


def _read_meta(out: Path) -> dict:
    try:
        return json.loads((out / META).read_text())
    except (OSError, ValueError):
        return {}


def _build_report(name: str, out: Path, log, workers: int = 1) -> Optional[str]:
    try:
        from gaitsim.report import build_report
    except ImportError as exc:
        log(f"report '{name}' not built: gaitsim.report is not available ({exc})")
        return None
    try:
        result = build_report(name, out, workers)
    except Exception as exc:
        log(f"report '{name}' failed: {type(exc).__name__}: {exc}")
        return None
    return str(result) if result is not None else name


# --------------------------------------------------------------------------------------------
# Classifying a finished sweep folder

def classify_sweep(out: str | Path, warmup: float | None = None):
    """Per-episode table of a sweep folder: the manifest's episodes, classified afresh from their files.

    Returns ``(df, problems)``: columns episode, hash, the swept keys, status, file, then every
    summary figure (one clashing with a swept key is named ``measured_<key>``); ``problems``
    lists files that could not be read. ``warmup`` overrides the analysis warm-up, s.
    """
    import pandas as pd
    from gaitsim.analysis.summary import _analysis_config, episode_params, summarize
    from gaitsim.record import EpisodeFileError, read_episode

    out = Path(out)
    if not (out / MANIFEST).exists():
        raise SweepError(f"{out}: no {MANIFEST} (not a sweep folder)")
    manifest = read_manifest(out)
    swept = [k for k in (_read_meta(out).get("swept_keys") or []) if k in manifest.columns]
    rows, problems = [], []
    for r in manifest.to_dict("records"):
        row = {"episode": r.get("episode"), "hash": r.get("hash")}
        row.update({k: (None if _isnan(r.get(k)) else r.get(k)) for k in swept})
        file = r.get("file")
        if not isinstance(file, str) or not file:
            row.update(status=r.get("status"), file="")
            rows.append(row)
            continue
        try:
            traces, attrs = read_episode(out / file)
            a = _analysis_config(attrs)
            if warmup is not None:
                a.warmup = warmup
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                summary = summarize(traces, attrs, a)
        except EpisodeFileError as exc:
            problems.append(str(exc))
            row.update(status="unreadable", file=file)
            rows.append(row)
            continue
        row.update(status=summary.get("status"), file=file)
        p = episode_params(attrs)  # what the 3x3 table needs to pick its episodes (table.rule_population)
        for k in ("k2", "ramp", "push"):
            row.setdefault(k, p[k])
        for k, v in summary.items():
            if k in ("name", "status", "file") or (k == "seed" and k in swept):
                continue
            row[k if k not in row else f"measured_{k}"] = v
        rows.append(row)
    return pd.DataFrame(rows), problems
