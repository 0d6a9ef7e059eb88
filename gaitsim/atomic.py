"""Results written atomically: a temporary file in the target folder, then renamed onto the name, so a
reader never sees half an episode file, table, figure or movie and an interrupted write leaves the old
file or none (gaitsim.record, the report, the sweep's manifest, gaitsim.animation).

Kept free of numpy, pandas and h5py so the sweep can import it at no cost.
"""
from __future__ import annotations

import contextlib
import os
import tempfile
from pathlib import Path


@contextlib.contextmanager
def replacing(path: Path, sync: bool = True, suffix: str = ".tmp"):
    """A temporary file beside ``path`` (same folder, so the rename is atomic; hidden, ending in
    ``suffix``), with the permissions a plain ``open`` would give; leaving the block without an error
    renames it onto ``path`` (after an fsync when ``sync``), with an error removes it."""
    path = Path(path)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=suffix, dir=path.parent)
    try:
        mask = os.umask(0)
        os.umask(mask)
        os.fchmod(fd, 0o666 & ~mask)
        os.close(fd)
        yield Path(tmp)
        if sync:
            with open(tmp, "rb+") as f:
                os.fsync(f.fileno())
        os.replace(tmp, path)
    finally:
        Path(tmp).unlink(missing_ok=True)


def write_text_atomic(path: Path, text: str) -> None:
    """Write a text result (a table, the manifest) atomically."""
    with replacing(path) as tmp:
        tmp.write_text(text)
