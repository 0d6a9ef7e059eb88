"""Noisy load sensors: does the emergent gait hinge on the exact contact force? (feedback.load_noise)

The main job run again with zero-mean noise on every foot's load sensor (gaitsim.sensor_noise; the
CPG gets the noisy load, the record keeps the physical force), nothing else changed:

    gaitsim sweep configs/paper.yaml --set feedback.load_noise=0.5 --out results/paper_noise0.5   # and 1, 2
    python studies/load_noise.py results/paper results/paper_noise0.5 results/paper_noise1 results/paper_noise2
    python studies/scorecard.py results/paper results/paper_noise0.5 results/paper_noise1 results/paper_noise2

This script sets each folder's constant-speed episodes beside the first folder's, episode by episode
(the same speed target, k2, seed, initial pitch and push): how many keep their gait, and which change to
what. Without load feedback (k2 = 0) the noise never reaches the CPG (-k2 x noise = 0), so those
episodes must repeat the first folder's exactly: a check that the noise acts through eq. (1) only.

    python studies/load_noise.py window [--csv FILE]

asks whether the noise *selects* a gait or *makes* it: at the medium speeds where 2 N of noise turns the
trot into canters and gallops, the noise acts for the first 15 s only and the gait is read over the last
15 s of 35 (analysis.warmup = 20), beside the same episodes with the noise on throughout and without it.
A gait that outlives the noise is an attractor of the noiseless model, beside its trot (the same
parameters, another gait by history, as the paper's ramps); one that goes back to the trot was held
by the noise.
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
    both = ref.add_suffix("_ref").join(other, how="inner")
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


WINDOW = dict(sigma=2.0, until=15.0, duration=35.0, warmup=20.0, speeds=(1.08, 1.3, 1.48), seeds=range(6))


def noise_until(until: float):
    """A replacement for gaitsim.sensor_noise.load_noise_for whose noise stops after ``until`` s."""
    from gaitsim.sensor_noise import load_noise_for

    def noise_for(cfg):
        noise = load_noise_for(cfg)
        if noise is None:
            return None
        left, add = [int(round(until / cfg.physics.timestep))], noise.add

        def add_until(load):
            left[0] -= 1
            return add(load) if left[0] >= 0 else load
        noise.add = add_until
        return noise
    return noise_for


def window_row(job: dict) -> dict:
    """One episode of the window study: ``job['noise']`` is 'none', 'always' or 'first 15 s'."""
    import gaitsim.episode as episode
    from gaitsim.sensor_noise import load_noise_for
    from quick import run_overrides
    w = WINDOW
    ov = [f"speed={job['target']}", f"seed={job['seed']}", f"duration={w['duration']}", f"analysis.warmup={w['warmup']}"]
    if job["noise"] != "none":
        ov.append(f"feedback.load_noise={w['sigma']}")
    if job["noise"] == "first 15 s":
        episode.load_noise_for = noise_until(w["until"])
    try:
        row = run_overrides(ov)
    finally:
        episode.load_noise_for = load_noise_for
    row.update(job)
    return row


def window(csv: str | None) -> None:
    from quick import run_study
    jobs = [dict(noise=n, target=v, seed=s, k2=0.07) for n in ("none", "always", "first 15 s")
            for v in WINDOW["speeds"] for s in WINDOW["seeds"]]
    run_study(window_row, jobs, ["noise", "target"], csv)


if __name__ == "__main__":
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    if sys.argv[1:2] == ["window"]:
        window(sys.argv[3] if sys.argv[2:3] == ["--csv"] else None)
        sys.exit(0)
    if len(sys.argv) < 3:
        sys.exit("usage: python studies/load_noise.py REFERENCE_FOLDER FOLDER...")
    main(sys.argv[1:])
