"""Print path 4's speed map (studies/s_peak_model.yaml) as one `--set speed_map=[...]` for any sweep config.

    gaitsim sweep configs/paper.yaml --set "$(python studies/s_peak_set.py)" --out results/paper_s_peak
    gaitsim sweep studies/held_out_seeds.yaml --set "$(python studies/s_peak_set.py)" --out results/held_out_s_peak

A sweep file's `base:` cannot be swapped from the command line, and the main job's grid lives in configs/paper.yaml,
so the candidate's map travels as an override instead of a second copy of that grid.
"""
from pathlib import Path

import yaml

MODEL = Path(__file__).with_name("s_peak_model.yaml")


def speed_map_override(path: Path = MODEL) -> str:
    points = yaml.safe_load(path.read_text())["speed_map"]
    return "speed_map=[" + ", ".join("{" + ", ".join(f"{k}: {v}" for k, v in p.items()) + "}" for p in points) + "]"


if __name__ == "__main__":
    print(speed_map_override())
