"""Score `gaitsim sweep studies/sensitivity.yaml`: the shipped model with one fixed constant 10% off, per row.

    python studies/sensitivity.py results/sensitivity [--follow-up results/sensitivity_bands] [--speed] [--md OUT.md]
    python studies/sensitivity.py results/sensitivity_ramps --ramps [--md OUT.md]

Reads only the sweep's manifest.csv (each varied key is a swept column, empty where not varied). Per variant:
the gait of every k2 > 0 episode, by target speed and seed ('~' before it: not steady; 'X': fell; '.': not run); how many of the
nine gaits appear steadily; how many episodes keep the shipped model's gait, seed for seed; the k2 = 0 control's
trots; the 3x3 rule's share (gaitsim.analysis.table.rule_share, steady episodes with both tilts measured).
With ``--follow-up`` (studies/sensitivity_bands.yaml: more speeds and seeds where a gait was missing), two more
columns: the gaits found in either folder, and those still missing. With ``--ramps`` (studies/sensitivity_ramps.yaml):
per variant, each ramp's gaits held >= 5 strides in a row, whether they pass the paper's order (studies/scorecard.py's
test), the walk each deceleration ends in and each ramp's canter strides (then their median over the variants'
ramps). With ``--speed``, the k2 = 0 control's measured speed over the shipped model's
(studies/sensitivity_speed_path.yaml moves every target's speed).
"""
from __future__ import annotations

import argparse
import re
from pathlib import Path

import pandas as pd

from gaitsim import load_config
from gaitsim.analysis.gaits import GAITS, follows
from gaitsim.analysis.summary import final_walk
from gaitsim.analysis.table import rule_share
from gaitsim.atomic import write_text_atomic
from quick import MODEL  # studies/ is the script's folder
from scorecard import ACCEL_SEQUENCE, DECEL_SEQUENCE, established

SHORT = {"trot": "T", "LS-walk": "LS", "DS-walk": "DS", "R-canter": "RC", "L-canter": "LC", "U-canter-1": "U1",
         "U-canter-2": "U2", "RT-gallop": "RG", "LT-gallop": "LG"}
GRID_KEYS = ("speed", "feedback.k2", "seed")
SHIPPED = load_config(MODEL)
SHIPPED_K2 = (0.0, SHIPPED.feedback.k2)   # the control and the shipped gain: not a variant
SPEED_PATH_KEY = re.compile(r"speed_map\.(\d+)\.(\w+)$")   # studies/sensitivity_speed_path.yaml's keys


def variants(m: pd.DataFrame, draws: dict | None = None) -> pd.Series:
    """Each row's variant: 'key=value' for the one varied column set in its block, 'shipped', 'speed_map.KEY xF' for
    a row of studies/sensitivity_speed_path.yaml (one speed parameter times F at every speed_map point), or 'joint N'
    for a row of studies/sensitivity_joint*.yaml that sets several constants (N numbers the draws in the order they
    first appear; a draw's k2 = 0 control gets its number, as k2 is not part of the draw's identity). ``draws``
    (values -> N, filled in here) carries the numbering over to another folder's manifest: a follow-up's draw gets
    the number of the same values."""
    keys = [c for c in m.columns if "." in c and c not in GRID_KEYS]   # swept config keys are dotted
    draws = {} if draws is None else draws
    def name(row) -> str:
        varied = [k for k in keys if pd.notna(row[k])]
        path = speed_path_variant(row, varied)
        if path:
            return path
        if len(varied) > 1:
            return f"joint {draws.setdefault(tuple((k, row[k]) for k in varied), len(draws) + 1)}"
        if varied:
            return f"{varied[0]}={row[varied[0]]:g}"
        k2 = row["feedback.k2"]
        return "shipped" if any(abs(k2 - v) < 1e-12 for v in SHIPPED_K2) else f"feedback.k2={k2:g}"
    return m.apply(name, axis=1)


def speed_path_variant(row, varied: list[str]) -> str | None:
    """'speed_map.KEY xF' when ``varied`` is one speed parameter at every point, each the shipped value times F."""
    found = [SPEED_PATH_KEY.match(k) for k in varied]
    if not found or not all(found) or len({f.group(2) for f in found}) != 1 or len(found) != len(SHIPPED.speed_map):
        return None
    key = found[0].group(2)
    factors = {round(row[k] / getattr(SHIPPED.speed_map[int(f.group(1))], key), 3) for k, f in zip(varied, found)}
    if len(factors) != 1:
        return None
    return f"speed_map.{key} x{factors.pop():g}"


def speed_factor(m: pd.DataFrame) -> pd.Series:
    """Per variant, the k2 = 0 control's measured speed over the shipped model's at the same target and seed: the
    median and range (a speed-path variant moves every target's speed; the fixed constants move it a little)."""
    m = m.assign(variant=variants(m))
    off = m[(m["feedback.k2"] == 0) & (m.status == "ok")].set_index(["speed", "seed"])
    shipped = off[off.variant == "shipped"].measured_speed
    ratio = off.measured_speed / shipped.reindex(off.index).to_numpy()
    return ratio.groupby(off.variant.to_numpy()).apply(
        lambda r: f"{r.median():.2f} ({r.min():.2f}-{r.max():.2f})" if r.notna().any() else "-")


def label(row) -> str:
    if row.status != "ok":
        return {"fell": "X", "pending": ".", "interrupted": "."}.get(row.status, "!")
    g = SHORT.get(row.gait, "?")
    return g if row.steady else "~" + g


def score(m: pd.DataFrame) -> pd.DataFrame:
    m = m.assign(variant=variants(m), label=m.apply(label, axis=1)).sort_values(["speed", "seed"], kind="stable")
    on, off = m[m["feedback.k2"] > 0], m[m["feedback.k2"] == 0]
    shipped = on[on.variant == "shipped"].set_index(["speed", "seed"]).label
    rows = []
    for v in dict.fromkeys(m.variant):    # in the sweep's order
        d, d0 = on[on.variant == v], off[off.variant == v]
        steady = d[d.steady.astype(bool) & (d.status == "ok")]
        same = (d.set_index(["speed", "seed"]).label == shipped.reindex(d.set_index(["speed", "seed"]).index))
        n, k = rule_share(d[d.status == "ok"])
        rows.append({
            "variant": v,
            "gaits, k2 > 0 (by target speed, then seed)": " | ".join(
                " ".join(g.label) for _, g in d.groupby("speed", sort=True)),
            "nine": f"{steady.gait[steady.gait.isin(GAITS)].nunique()}/9",
            "missing": " ".join(SHORT[g] for g in GAITS if g not in set(steady.gait)) or "-",
            "as shipped": f"{int(same.sum())}/{len(d)}" if len(shipped) else "-",
            "k2 = 0 trots": f"{int(((d0.gait == 'trot') & (d0.status == 'ok')).sum())}/{len(d0)}" if len(d0) else "-",
            "falls": int((d.status == "fell").sum() + (d0.status == "fell").sum()),
            "3x3": f"{n}/{k} ({100 * n / max(k, 1):.0f}%)"})
    return pd.DataFrame(rows)


def steady_gaits(m: pd.DataFrame, draws: dict) -> pd.Series:
    """Per variant, the set of gaits its steady k2 > 0 episodes show (variants named on the whole manifest with the
    numbering ``draws``, so a draw's number is the one score() gives it)."""
    keep = (m["feedback.k2"] > 0) & m.steady.astype(bool) & (m.status == "ok")
    return m[keep].gait.groupby(variants(m, draws)[keep]).apply(set)


def with_follow_up(table: pd.DataFrame, m: pd.DataFrame, follow_up: pd.DataFrame) -> pd.DataFrame:
    """``table`` (score(m)) with the gaits of both folders together: how many of the nine, and which are missing."""
    draws: dict = {}
    a = steady_gaits(m, draws)
    b = steady_gaits(follow_up, draws)   # the same values, the same number
    both = [a.get(v, set()) | b.get(v, set()) for v in table.variant]
    return table.assign(**{"nine, with follow-up": [f"{len(u & set(GAITS))}/9" for u in both],
                           "still missing": [" ".join(SHORT[g] for g in GAITS if g not in u) or "-" for u in both]})


def ramp_score(m: pd.DataFrame, ramps: list[dict]) -> pd.DataFrame:
    """One row per variant of a ramp sweep (``m`` its manifest, ``ramps`` report.collect's ramp records)."""
    names = variants(m)
    variant = dict(zip(m.file, names))
    rows: dict[str, dict] = {}
    for r in sorted(ramps, key=lambda r: (r["ramp_kind"] != "accel", r["seed"])):
        v = variant.get(r["file"])
        row = rows.setdefault(v, {"variant": v, "accel in order": 0, "decel in order": 0, "decel ends": [],
                                  "canter strides": []})
        seq = established(r["timeline"]) if r["status"] == "ok" else []
        kind = r["ramp_kind"]
        row[f"{kind} seed {r['seed']}"] = " > ".join(SHORT.get(g, g) for g in seq) if r["status"] == "ok" else "X"
        canters = canter_count(r)
        row["canter strides"].append(f"{kind[0]}{r['seed']}:{canters if canters is not None else 'X'}")
        row[f"{kind} in order"] += follows(seq, ACCEL_SEQUENCE if kind == "accel" else DECEL_SEQUENCE)
        if kind == "decel" and r["status"] == "ok":
            row["decel ends"].append(SHORT.get(final_walk(r["timeline"]), "none"))
    order = list(dict.fromkeys(names))
    out = pd.DataFrame([rows[v] for v in order if v in rows])
    return out.assign(**{"decel ends": out["decel ends"].str.join(" "),
                         "canter strides": out["canter strides"].str.join(" ")})


def canter_count(ramp: dict) -> int | None:
    """A ramp record's R- and L-canter strides, anywhere in the ramp, held or not (None: the ramp did not finish)."""
    if ramp["status"] != "ok":
        return None
    return sum(s["gait"] in ("R-canter", "L-canter") for s in ramp["timeline"])


def canter_strides(m: pd.DataFrame, ramps: list[dict]) -> dict[str, list[int]]:
    """The canter strides of each finished variant ramp (the shipped model left out), by ramp kind."""
    variant = dict(zip(m.file, variants(m)))
    out: dict[str, list[int]] = {"accel": [], "decel": []}
    for r in ramps:
        n = canter_count(r)
        if n is not None and variant.get(r["file"]) != "shipped":
            out[r["ramp_kind"]].append(n)
    return out


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("folder", type=Path)
    ap.add_argument("--follow-up", type=Path, help="a sweep folder of studies/sensitivity_bands.yaml")
    ap.add_argument("--ramps", action="store_true", help="the folder is a ramp sweep (studies/sensitivity_ramps.yaml)")
    ap.add_argument("--speed", action="store_true",
                    help="add the k2 = 0 control's measured speed over the shipped model's (median, range)")
    ap.add_argument("--md", type=Path, help="also write the table as Markdown here")
    args = ap.parse_args()
    m = pd.read_csv(args.folder / "manifest.csv")
    if args.ramps:
        from gaitsim.report import collect
        ramps = collect(args.folder)[1]
        table = ramp_score(m, ramps)
    else:
        table = score(m)
        if args.speed:
            table = table.assign(**{"speed x (k2 = 0)": table.variant.map(speed_factor(m)).fillna("-")})
    if args.follow_up:
        table = with_follow_up(table, m, pd.read_csv(args.follow_up / "manifest.csv"))
    with pd.option_context("display.width", 250, "display.max_colwidth", 90, "display.max_rows", 100):
        print(table.to_string(index=False))
    if args.ramps:
        for kind, n in canter_strides(m, ramps).items():
            if n:
                q1, med, q3 = pd.Series(n).quantile([0.25, 0.5, 0.75])
                print(f"{kind}: canter strides per variant ramp, median {med:g} (quartiles {q1:g}-{q3:g}), "
                      f"none in {sum(x == 0 for x in n)} of {len(n)}")
    if args.md:
        lines = ["| " + " | ".join(table.columns) + " |", "|" + "---|" * len(table.columns)]
        lines += ["| " + " | ".join(str(v).replace("|", "\\|") for v in r) + " |" for r in table.itertuples(index=False)]
        write_text_atomic(args.md, "\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
