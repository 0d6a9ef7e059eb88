"""The gait over target speed x lean, from the lean studies (docs/reproduction.md, sections 4 and 6).

    python studies/lean_map_figure.py results/push_slow results/push_canter results/push_mid results/push_top \
        --out docs/figures/fig_lean_map

Each folder's summary.csv (constant-speed, k2 > 0 episodes; pushed and unpushed). Rows: the push on the
torso (perturbation.push, N; + forward loads the fore feet), columns: the target speed; each cell split
into its seeds; a dot where the episode's measured tilts are its gait's own cell of the 3x3 table.
"""
from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd

from gaitsim import figures
from gaitsim.analysis.table import obeys_rule


def lean_frame(folders: list[Path]) -> pd.DataFrame:
    """The constant-speed k2 > 0 rows of the folders' summary.csv, one per (speed, push, seed), with
    ``own_cell``: steady and its tilts are the cell the rule names for its gait."""
    d = pd.concat([pd.read_csv(Path(f) / "summary.csv") for f in folders], ignore_index=True)
    d = d[~d.ramp.astype(bool) & (d.k2 > 0)].drop_duplicates(["speed_param", "push", "seed"])
    return d.assign(own_cell=d.steady.astype(bool) & obeys_rule(d))


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folders", nargs="+", type=Path)
    ap.add_argument("--out", type=Path, default=Path("fig_lean_map"))
    a = ap.parse_args(argv)
    d = lean_frame(a.folders)
    made = figures.gait_map(d, a.out, rows="push", row_label="push on the torso [N] (+ forward)", mark="own_cell",
                            title="Gait by speed and lean, k2 = 0.07")
    print("\n".join(str(p) for p in made))
    for (v, f), e in d.groupby(["speed_param", "push"]):
        print(f"{v:g} m/s, push {f:+g} N: { {g: int(n) for g, n in e.gait.value_counts().items()} }, own cell {int(e.own_cell.sum())}/{len(e)}")


if __name__ == "__main__":
    main()
