"""Tuning helper: write a URDF whose Geometry differs from the shipped one.

    python studies/variant_urdf.py /tmp/com_back1cm.urdf com_x=-0.01
    python studies/quick.py 'model.urdf=/tmp/com_back1cm.urdf speed=0.25'

The shipped model is never touched: the variant is a study, not a modelling choice.
"""
from __future__ import annotations

import dataclasses
import os
import sys
import tempfile
from pathlib import Path

from gaitsim.model import Geometry, quadruped_urdf


def variant(overrides: list[str]) -> Geometry:
    """Geometry() with ``name=value`` overrides (floats)."""
    fields = {f.name for f in dataclasses.fields(Geometry)}
    kw = {}
    for ov in overrides:
        name, _, value = ov.partition("=")
        if name not in fields:
            raise SystemExit(f"unknown Geometry field {name!r}; expected one of {sorted(fields)}")
        kw[name] = float(value)
    return Geometry(**kw)


def cached_urdf(**fields: float) -> Path:
    """The variant's URDF in a temporary folder (studies call it from many workers). The text is
    regenerated each call, so a file left by an older Geometry() is rewritten, never reused."""
    text = quadruped_urdf(variant([f"{k}={v}" for k, v in fields.items()]))
    folder = Path(tempfile.gettempdir()) / "gaitsim_variants"
    path = folder / (("_".join(f"{k}{v:g}" for k, v in sorted(fields.items())) or "shipped") + ".urdf")
    if not path.exists() or path.read_text() != text:
        folder.mkdir(exist_ok=True)
        tmp = path.with_suffix(f".{os.getpid()}.tmp")
        tmp.write_text(text)
        tmp.replace(path)   # two workers may write the same body: each write is whole
    return path


if __name__ == "__main__":
    if len(sys.argv) < 2:
        raise SystemExit(__doc__)
    out = Path(sys.argv[1])
    out.write_text(quadruped_urdf(variant(sys.argv[2:])))
    print(out)
