"""Which code made an episode: a digest of the modules that produce the traces, and the git commit.

``versions.gaitsim`` alone cannot tell two files apart (the package version does not change with
every commit), so every episode file also carries ``source_sha256``: the SHA-256 of the modules
whose code decides the traces (body, CPG, controller, config resolution, the episode loop, the
URDF writer, the HDF5 writer). The analysis, report and sweep modules are left out on purpose: a
change there changes how traces are read, not the traces, and must not make finished episodes
stale. A sweep reruns a finished episode whose file has another digest (gaitsim/sweep.py).
Both engines' bodies are in the one digest, so an edit to either marks every finished episode stale,
Bullet's and MuJoCo's alike: a rerun too many, never a stale file kept.
``file_digest`` names a model file by content (the episode's ``urdf_sha256``, the sweep's episode names).
"""
from __future__ import annotations

import functools
import hashlib
import subprocess
from pathlib import Path

PACKAGE = Path(__file__).resolve().parent
TRACE_MODULES = ("_quiet.py", "body.py", "body_mujoco.py", "config.py", "controller.py", "cpg.py", "episode.py", "model.py",
                 "record.py")


@functools.lru_cache(maxsize=1)
def source_digest() -> str:
    """SHA-256 (hex) over the names and bytes of ``TRACE_MODULES`` (the same in a checkout and an install)."""
    h = hashlib.sha256()
    for name in TRACE_MODULES:
        h.update(name.encode() + b"\0" + (PACKAGE / name).read_bytes() + b"\0")
    return h.hexdigest()


_DIGESTS: dict[tuple, str] = {}


def file_digest(path: Path) -> str:
    """SHA-256 (hex) of a file's bytes, ``"missing"`` if it cannot be read; cached by path, mtime and size
    (a sweep asks for its URDF's digest once per episode)."""
    try:
        st = path.stat()
    except OSError:
        return "missing"
    key = (str(path), st.st_mtime_ns, st.st_size)
    if key not in _DIGESTS:
        _DIGESTS[key] = hashlib.sha256(path.read_bytes()).hexdigest()
    return _DIGESTS[key]


@functools.lru_cache(maxsize=1)
def git_commit() -> str:
    """The checkout's commit, with ``+dirty`` if tracked files differ from it; ``""`` for an install
    without git (then ``source_digest`` alone names the code)."""
    try:
        def git(*args):
            return subprocess.run(["git", "-C", str(PACKAGE), *args], capture_output=True, text=True,
                                  timeout=10, check=True).stdout.strip()
        git("ls-files", "--error-unmatch", "episode.py")  # this copy is the checkout's, not an install in it
        commit = git("rev-parse", "HEAD")
        dirty = git("status", "--porcelain", "--untracked-files=no", "--", ".")
    except (OSError, subprocess.SubprocessError):
        return ""
    return commit + ("+dirty" if dirty else "")
