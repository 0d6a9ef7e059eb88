"""Tuning helper: write a URDF whose Geometry differs from the shipped one.

    python studies/variant_urdf.py /tmp/com_back1cm.urdf com_x=-0.01
    python studies/quick.py 'model.urdf=/tmp/com_back1cm.urdf speed=0.25'

The shipped model is never touched: the variant is a study, not a modelling choice. A config does
the same without a file: ``--set model.geometry.com_x=-0.01`` (docs/config.md); this helper is
that key's URDF written to a path of your choice, checked the same way.
"""
from __future__ import annotations

import sys
from pathlib import Path

from gaitsim.config import ConfigError, config_from_dict

if __name__ == "__main__":
    if len(sys.argv) < 2:
        raise SystemExit(__doc__)
    out = Path(sys.argv[1])
    try:
        cfg = config_from_dict({}, overrides=[f"model.geometry.{ov}" for ov in sys.argv[2:]])
    except ConfigError as e:
        raise SystemExit(f"error: {e}")
    out.write_text(cfg.urdf_path().read_text())
    print(out)
