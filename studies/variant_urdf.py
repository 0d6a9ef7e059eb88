"""Tuning helper: write a URDF whose Geometry differs from the shipped one.

    python studies/variant_urdf.py /tmp/com_back1cm.urdf com_x=-0.01
    python studies/quick.py 'model.urdf=/tmp/com_back1cm.urdf speed=0.25'

The shipped model is never touched: the variant is a study, not a modelling choice. A config does
the same without a file: ``--set model.geometry.com_x=-0.01`` (docs/config.md).
"""
from __future__ import annotations

import dataclasses
import sys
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


if __name__ == "__main__":
    if len(sys.argv) < 2:
        raise SystemExit(__doc__)
    out = Path(sys.argv[1])
    out.write_text(quadruped_urdf(variant(sys.argv[2:])))
    print(out)
