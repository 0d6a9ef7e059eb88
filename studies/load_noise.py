"""Noisy load sensors: does the emergent gait hinge on the exact contact force? (feedback.load_noise)

The main job run again with zero-mean noise on every foot's load sensor (gaitsim.sensor_noise; the
CPG gets the noisy load, the record keeps the physical force), nothing else changed:

    gaitsim sweep configs/paper.yaml --set feedback.load_noise=1 --out results/paper_noise1
    gaitsim sweep configs/paper.yaml --set feedback.load_noise=3 --out results/paper_noise3
    python studies/load_noise.py results/paper results/paper_noise1 results/paper_noise3
    python studies/scorecard.py results/paper results/paper_noise1 results/paper_noise3

This script sets each folder's constant-speed episodes beside the first folder's, episode by episode
(the same speed target, k2, seed, initial pitch and push): how many keep their gait, and which change to
what. Without load feedback (k2 = 0) the noise never reaches the CPG (-k2 x noise = 0), so those
episodes must repeat the first folder's exactly: a check that the noise acts through eq. (1) only.
"""
from __future__ import annotations

import sys
from pathlib import Path

import pandas as pd

KEYS = ["k2", "speed_param", "seed", "initial_pitch", "push"]


def constant_speed(folder: Path) -> pd.DataFrame:
    df = pd.read_csv(folder / "summary.csv")
    return df[~df.ramp.astype(bool)].set_index(KEYS)


def compare(ref: pd.DataFrame, other: pd.DataFrame) -> dict:
    both = ref.join(other, lsuffix="_ref", rsuffix="", how="inner")
    fed = both.index.get_level_values("k2") > 0
    unpushed = both.index.get_level_values("push") == 0
    model, free = both[fed & unpushed], both[~fed]
    changed = model[model.gait != model.gait_ref]
    return {
        "k2 = 0 same gait": f"{(free.gait == free.gait_ref).sum()}/{len(free)}",
        "k2 = 0 same speed (1e-9)": f"{((free.speed - free.speed_ref).abs() < 1e-9).sum()}/{len(free)}",
        "k2 > 0 same gait": f"{(model.gait == model.gait_ref).sum()}/{len(model)}",
        "k2 > 0 steady": f"{model.steady.astype(bool).sum()}/{len(model)} (ref {model.steady_ref.astype(bool).sum()})",
        "falls": int((both.status != "ok").sum()),
        "changed": "; ".join(f"{v:g} m/s seed {int(s)}{'' if ip == 0 else f' pitch {ip:+g}'}: {a} -> {b}"
                             for (_, v, s, ip, _), a, b in zip(changed.index, changed.gait_ref, changed.gait)),
    }


def main(folders: list[str]) -> None:
    ref_dir, *others = map(Path, folders)
    ref = constant_speed(ref_dir)
    for d in others:
        print(f"## {d} against {ref_dir}")
        for k, v in compare(ref, constant_speed(d)).items():
            print(f"- {k}: {v}")


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit("usage: python studies/load_noise.py REFERENCE_FOLDER FOLDER...")
    main(sys.argv[1:])
