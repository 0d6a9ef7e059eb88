"""gaitsim: quadruped gaits emerging from CPGs with leg-loading feedback.

A reproduction of Fukuoka, Habu & Fukui (2015), Sci. Rep. 5:8169, in PyBullet.

The plain Python API (what the CLI calls)::

    from gaitsim import load_config, run_episode, classify_file
    cfg = load_config("configs/trot.yaml", overrides=["speed=1.1"])
    result = run_episode(cfg)            # traces in memory
    result.save("trot.h5")               # atomic HDF5 write
    summary = classify_file("trot.h5")   # gaits, lags, tilts
"""

__version__ = "0.1.0"

LEGS = ("LF", "RF", "LH", "RH")
"""Column order of every per-leg array in gaitsim (and of the HDF5 `legs` attribute)."""

from gaitsim.config import ConfigError, EpisodeConfig, load_config  # noqa: E402
from gaitsim.episode import EpisodeResult, run_episode  # noqa: E402
from gaitsim.analysis import classify_file  # noqa: E402

__all__ = [
    "LEGS",
    "ConfigError",
    "EpisodeConfig",
    "EpisodeResult",
    "load_config",
    "run_episode",
    "classify_file",
    "__version__",
]
