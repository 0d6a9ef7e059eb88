"""Study: the shipped model scaled up by dynamic similarity (gap 2: is the speed scale only size?).

    python studies/similar_body.py [--scale 2.0] [--seeds 4] [--csv F]
    python studies/similar_body.py --write   # (re)writes studies/model_x2.yaml, paper_x2.yaml, held_out_seeds_x2.yaml
    gaitsim sweep studies/paper_x2.yaml      # the whole main job on the body twice as large
    gaitsim sweep studies/held_out_seeds_x2.yaml   # the held-out seeds on it

Every length of the model (body, leg lengths and targets, foot, fall height) times ``scale`` = L,
masses and gravity unchanged; then every time scales with sqrt(L): the CPG's Tr and Ta, the time
step, the episode, the start-up blend and the warm-up; speeds with sqrt(L) (the speed map's labels
and the targets run); hip gains (torque per rad) with L, hip damping with L^1.5, leg stiffness with
1/L, leg damping with 1/sqrt(L). Angles, the CPG's weights and tonic input, k1 and k2 (load in N)
stay. Such a body obeys the same dimensionless equations, so it should walk, trot, canter and gallop
at the shipped model's target speeds times sqrt(L) (Froude similarity): with L = 2 (hips +-0.24 m, a
0.38 m stance leg) the shipped canters at 1.55 m/s would come at 2.19 m/s, the paper's 2.2. Bullet's
contact handling has fixed length scales (margins, thresholds), so the match is measured, not assumed.
The cost is in the CPG: Tr and Ta sqrt(L) times the recovered 0.0473 / 0.6 s. Prints, per target
speed, the shipped model's gaits (seeds 0..n-1 at k2 = 0.07, from the same run here) beside the
scaled body's at sqrt(L) times that speed, plus one k2 = 0 episode of each.
"""
from __future__ import annotations

import argparse
import math
from multiprocessing import get_context

import pandas as pd

from quick import MODEL, run_overrides

SPEEDS = [0.23, 1.08, 1.3, 1.55, 1.6, 1.85, 2.4, 2.7]
LENGTHS = ["torso_length", "torso_width", "torso_height", "hip_x", "upper_length", "lower_length",
           "knee_travel", "foot_radius"]


def scaled_overrides(scale: float) -> list[str]:
    """The override set that makes configs/model.yaml the body ``scale`` times as large.

    The cpg/pd keys the speed map gives (and so shadows) are left out: the map's scaled points
    set them, and gaitsim refuses an override that would change nothing. ``scaled_model`` scales
    them too, so that the written file is consistent throughout."""
    import yaml

    from gaitsim.config import SHADOWED_KEY
    cfg = yaml.safe_load(MODEL.read_text())
    shadowed = {SHADOWED_KEY[k] for k in cfg["speed_map"][0] if k in SHADOWED_KEY}
    return [o for o in _every_scaled_value(scale) if o.split("=")[0] not in shadowed]


def _every_scaled_value(scale: float) -> list[str]:
    import yaml

    from gaitsim.model import Geometry
    cfg = yaml.safe_load(MODEL.read_text())
    g, r = Geometry(), math.sqrt(scale)
    ov = [f"model.geometry.{k}={getattr(g, k) * scale:.6g}" for k in LENGTHS]
    for phase in ("swing", "stance"):
        pd_ = cfg["pd"][phase]
        ov += [f"pd.{phase}.hip_kp={pd_['hip_kp'] * scale:.6g}", f"pd.{phase}.hip_kd={pd_['hip_kd'] * scale ** 1.5:.6g}",
               f"pd.{phase}.length_target={pd_['length_target'] * scale:.6g}",
               f"pd.{phase}.length_kp={pd_['length_kp'] / scale:.6g}", f"pd.{phase}.length_kd={pd_['length_kd'] / r:.6g}"]
    for i, p in enumerate(cfg["speed_map"]):
        ov += [f"speed_map.{i}.speed={p['speed'] * r:.6g}", f"speed_map.{i}.stance_hip_kp={p['stance_hip_kp'] * scale:.6g}",
               f"speed_map.{i}.stance_length_kp={p['stance_length_kp'] / scale:.6g}",
               f"speed_map.{i}.swing_length_target={p['swing_length_target'] * scale:.6g}"]
    ov += [f"cpg.tr={cfg['cpg']['tr'] * r:.6g}", f"cpg.ta={cfg['cpg']['ta'] * r:.6g}",
           f"physics.timestep={cfg['physics']['timestep'] * r:.6g}",
           f"physics.record_rate={cfg['physics']['record_rate'] / r:.6g}",
           f"initial.startup={cfg['initial']['startup'] * r:.6g}", f"analysis.warmup={cfg['analysis']['warmup'] * r:.6g}",
           f"termination.min_height={cfg['termination']['min_height'] * scale:.6g}"]
    return ov


HERE = MODEL.parents[1] / "studies"


def _round(v: float) -> float:
    return float(f"{v:.6g}")


def scaled_model(scale: float) -> dict:
    """configs/model.yaml as a dict, made ``scale`` times as large (scaled_overrides and the shadowed keys)."""
    import yaml
    cfg = yaml.safe_load(MODEL.read_text())
    for o in _every_scaled_value(scale):
        key, value = o.split("=")
        *path, last = key.split(".")
        d = cfg
        for k in path:
            d = d[int(k)] if isinstance(d, list) else d.setdefault(k, {})
        d[last] = float(value)
    cfg["name"] = f"model_x{scale:g}"
    cfg["speed"], cfg["duration"] = _round(cfg["speed"] * math.sqrt(scale)), _round(cfg["duration"] * math.sqrt(scale))
    return cfg


def scaled_sweep(scale: float, model_file: str, source: Path = MODEL.parent / "paper.yaml") -> dict:
    """A sweep on the shipped model (configs/paper.yaml unless ``source`` says otherwise) run on the
    scaled model: speeds, durations, holds and the warm-up x sqrt(scale); seeds unchanged."""
    import yaml
    r = math.sqrt(scale)
    sw = yaml.safe_load(source.read_text())
    sw["base"] = model_file
    sw["duration"] = _round(sw["duration"] * r)
    sw["analysis"]["warmup"] = _round(sw["analysis"]["warmup"] * r)
    for block in sw["sweep"]:
        if "duration" in block.get("set", {}):
            block["set"]["duration"] = _round(block["set"]["duration"] * r)
        for part in (block.get("grid", {}), block.get("zip", {})):
            if "speed" in part:
                part["speed"] = [_round(v * r) if not isinstance(v, dict) else
                                 dict(v, start=_round(v["start"] * r), end=_round(v["end"] * r),
                                      hold=_round(v["hold"] * r)) for v in part["speed"]]
    return sw


HELD_OUT = HERE / "held_out_seeds.yaml"


def write_configs(scale: float = 2.0) -> list[Path]:
    """Write studies/model_x<scale>.yaml, studies/paper_x<scale>.yaml and studies/held_out_seeds_x<scale>.yaml
    (generated: do not edit)."""
    import yaml
    tag = f"x{scale:g}"
    head = (f"# GENERATED by `python studies/similar_body.py --write` (do not edit): {{}} made {scale:g} times\n"
            f"# as large by dynamic similarity (docs/reproduction.md, section 6, gap 2).\n")
    model = HERE / f"model_{tag}.yaml"
    root = HERE.parent
    model.write_text(head.format(MODEL.relative_to(root)) + yaml.safe_dump(scaled_model(scale), sort_keys=False))
    written = [model]
    for source in (MODEL.parent / "paper.yaml", HELD_OUT):
        out = HERE / f"{source.stem}_{tag}.yaml"
        run = f"# gaitsim sweep studies/{out.name}  -> results/{out.stem}/\n"
        out.write_text(head.format(source.relative_to(root)) + run
                       + yaml.safe_dump(scaled_sweep(scale, model.name, source), sort_keys=False))
        written.append(out)
    return written


def one(job: dict) -> dict:
    r = math.sqrt(job["scale"])
    ov = (scaled_overrides(job["scale"]) if job["scale"] != 1.0 else []) + [
        f"speed={job['target'] * r:.6g}", f"duration={job.get('duration', 20) * r:.6g}", f"seed={job['seed']}",
        f"feedback.k2={job['k2']}"]
    row = run_overrides(ov)
    row.update(job)
    return row


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--scale", type=float, default=2.0)
    ap.add_argument("--seeds", type=int, default=4)
    ap.add_argument("--csv")
    ap.add_argument("--write", action="store_true", help="write the scaled model and main job configs, run nothing")
    args = ap.parse_args()
    if args.write:
        for f in write_configs(args.scale):
            print(f"wrote {f}")
        raise SystemExit(0)
    jobs = [dict(scale=sc, target=v, seed=s, k2=0.07) for sc in (1.0, args.scale) for v in SPEEDS
            for s in range(args.seeds)]
    jobs += [dict(scale=sc, target=v, seed=0, k2=0.0) for sc in (1.0, args.scale) for v in SPEEDS]
    with get_context("spawn").Pool(2) as pool:
        df = pd.DataFrame(pool.map(one, jobs, chunksize=1))
    if args.csv:
        df.to_csv(args.csv, index=False)
    df["g"] = df.gait.where(df.steady, "~" + df.gait.astype(str)).where(df.status == "ok", "FELL")
    rows = []
    for v in SPEEDS:
        row = {"target (shipped)": v}
        for sc in (1.0, args.scale):
            x = df[(df.scale == sc) & (df.target == v)]
            f, z = x[x.k2 > 0].sort_values("seed"), x[x.k2 == 0]
            tag = "shipped" if sc == 1.0 else f"x{sc:g}"
            row[f"{tag}: speed"] = f"{f.speed.median():.2f}"
            row[f"{tag}: k2 = 0.07 by seed"] = " ".join(f.g)
            row[f"{tag}: k2 = 0"] = f"{z.g.iloc[0]} {57.3 * z.pitch_amplitude.iloc[0]:.2f} deg"
        rows.append(row)
    pd.set_option("display.width", 300, "display.max_colwidth", 120)
    print(pd.DataFrame(rows).to_string(index=False))
