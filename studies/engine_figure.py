"""The gait of every constant-speed k2 > 0 episode against its measured speed, one panel per engine (session 21;
DART added in session 25).

    python studies/engine_figure.py results/paper results/paper_mujoco results/paper_dart docs/figures/fig_engines

Two or more finished main jobs (the shipped one, and `gaitsim sweep configs/paper.yaml --set physics.engine=mujoco
--out results/paper_mujoco`, `... engine=dart --out results/paper_dart`); the unperturbed constant-speed episodes
with load feedback (no lean probes, no ramps), one panel per folder, drawn as the report's gait-versus-speed figure.
The last argument is the figure's path without suffix; writes PNG and SVG.
"""
from __future__ import annotations

import sys
from pathlib import Path

import pandas as pd

from gaitsim.figures import gait_vs_speed
from gaitsim.record import read_episode
from foot_slip import unperturbed  # studies/ is the script's folder, hence on sys.path

ENGINE_NAMES = {"pybullet": "Bullet", "mujoco": "MuJoCo", "dart": "DART"}


def constant_speed_with_feedback(folder: Path) -> pd.DataFrame:
    """The folder's summary rows of unperturbed constant-speed episodes with k2 > 0, with their engine's name."""
    s = unperturbed(folder)
    s = s[s.k2 > 0]
    if s.empty:
        raise SystemExit(f"{folder}: no constant-speed episode with k2 > 0")
    physics = read_episode(folder / s.file.iloc[0])[1]["physics"]      # the file's own record of its engine
    return s.assign(engine=f"{ENGINE_NAMES.get(physics['engine'], physics['engine'])} ({folder.name})")


if __name__ == "__main__":
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    df = pd.concat([constant_speed_with_feedback(Path(f)) for f in sys.argv[1:-1]])
    for p in gait_vs_speed(df, Path(sys.argv[-1]), panels="engine", title="{}, k2 = 0.07 /N"):
        print("wrote", p)
