"""The paper report: tables and figures from a finished sweep folder.

``build_report("paper", "results/paper")`` (called by ``gaitsim sweep configs/paper.yaml``) writes:

- ``summary.csv``: every episode (k2, speed, seed, initial pitch, all summary figures);
- ``tilt_table.md``: the 3x3 tilt-to-gait table (episodes and strides) and the rule share;
- ``gait_stats.md``: per gait, speed range, stride period, duty factor, flight, lags, ratio, footfalls;
- ``ramps.md``: the gait sequence of each ramp;
- figures ``fig_gaits``, ``fig_gait_vs_speed``, ``fig_pitch_amplitude``, ``fig_ramp_*`` (PNG + SVG);
- ``report.md``: all of the above on one page.
"""
from __future__ import annotations

import warnings
from collections import Counter
from pathlib import Path

import numpy as np
import pandas as pd

from gaitsim.analysis.events import swing_onsets
from gaitsim.analysis.footfalls import FOOTFALL_ORDER, episode_footfalls, footfall_gait
from gaitsim.analysis.gaits import GAIT_TABLE, GAITS, STATES, most_common_state, strides
from gaitsim.analysis.handover import RELATIONS, pair_handovers
from gaitsim.analysis.robustness import footfall_crosstab, level_threshold_sensitivity
from gaitsim.analysis.summary import (_analysis_config, episode_params, established_gaits, gait_timeline, summarize,
                                     timeline_runs)
from gaitsim.analysis.table import (GRADIENT_TITLE, cells_with_their_gait, lag_tilt_gradient_markdown, rule_share,
                                    tilt_table_markdown)
from gaitsim.analysis.tilt import stance_differences, stride_tilts, tilt_state
from gaitsim.atomic import write_text_atomic
from gaitsim.record import EpisodeFileError, read_episode


def _episode_files(out: Path) -> list[Path]:
    manifest = out / "manifest.csv"
    if manifest.exists():
        m = pd.read_csv(manifest)
        files = [out / f for f in m["file"].dropna() if isinstance(f, str) and f]
    else:
        files = sorted(out.glob("*.h5"))
    return [f for f in files if f.exists()]


def collect(out: Path, workers: int = 1) -> tuple[pd.DataFrame, list[dict], pd.DataFrame]:
    """(episode table, ramp records, per-stride table of constant-speed k2>0 episodes), the files
    read in manifest order; ``workers`` > 1 reads them in that many processes (the same tables)."""
    rows, ramps, stride_rows = [], [], []
    for part in _map_files(_collect_file, _episode_files(out), workers):
        if part is None:   # unreadable file
            continue
        row, ramp, strides_ = part
        rows.append(row)
        if ramp is not None:
            ramps.append(ramp)
        stride_rows += strides_
    return pd.DataFrame(rows), ramps, pd.DataFrame(stride_rows)


def _map_files(fn, files: list[Path], workers: int):
    """``map(fn, files)``, in ``workers`` processes when asked (results in the order of ``files``)."""
    if workers <= 1 or len(files) < 2:
        return map(fn, files)
    from gaitsim.sweep import process_pool
    with process_pool(workers) as pool:
        return list(pool.map(fn, files, chunksize=max(1, len(files) // (4 * workers))))


def _collect_file(f: Path) -> tuple[dict, dict | None, list[dict]] | None:
    """One episode file's summary row, its ramp record (ramps) and its stride rows (steady-speed
    episodes that ran to the end); None for a file that cannot be read."""
    try:
        traces, attrs = read_episode(f)
    except EpisodeFileError:
        return None
    p = episode_params(attrs)
    a = _analysis_config(attrs)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        s = summarize(traces, attrs, a)
    row = {"file": f.name, **p, **{k: v for k, v in s.items() if k not in ("seed",)}}
    if p["ramp"]:
        ramp = {**p, "file": f.name, "status": s.get("status"), "end_time": s.get("end_time"),
                "timeline": gait_timeline(traces, attrs, a)}
        return row, ramp, []
    stride_rows = []
    if s.get("status") == "ok":
        st = strides(swing_onsets(traces), a.level_threshold, t_from=a.warmup)
        windows = {w: stride_tilts(traces, st, w, a.tilt_threshold) for w in WINDOWS}
        chosen = windows.get(a.late_stance) or stride_tilts(traces, st, a.late_stance, a.tilt_threshold)
        stances = stance_differences(traces, st)
        feet = episode_footfalls(traces, st, a.level_threshold)
        hands = pair_handovers(traces, st)
        for i, (s_, tl) in enumerate(zip(st, chosen)):
            r = {"file": f.name, "k2": p["k2"], "speed": s.get("speed"), "gait": s_.gait,
                 "footfall_gait": footfall_gait(feet[i][0]), "steady_strides": a.steady_strides,
                 "level_threshold": a.level_threshold,
                 "episode_gait": s.get("gait"), "episode_steady": bool(s.get("steady")),
                 "lag1": s_.lag1, "lag2": s_.lag2, "tilt_pair1": tl[0], "tilt_pair2": tl[1],
                 "pitch_pair1": tl[2], "pitch_pair2": tl[3],
                 "load_diff_pair1": tl[4], "load_diff_pair2": tl[5],
                 "stance_diff_pair1": stances[i][0], "stance_diff_pair2": stances[i][1], "period": s_.period}
            for pair, (first, rel, delay) in hands[i].items():
                r.update({f"first_{pair}": first, f"handover_{pair}": rel, f"handover_delay_{pair}": delay})
            for w, rows_w in windows.items():
                r.update({f"pitch_pair1_w{w}": rows_w[i][2], f"pitch_pair2_w{w}": rows_w[i][3],
                          f"load_diff_pair1_w{w}": rows_w[i][4], f"load_diff_pair2_w{w}": rows_w[i][5]})
            stride_rows.append(r)
    return row, None, stride_rows


WINDOWS = (0.25, 0.5, 1.0)  # latter fractions of a pair's common stance compared in the report


def _split_cut(st: pd.DataFrame) -> float:
    """The |lag| from which a pair counts as split: the level threshold the strides were named with."""
    if "level_threshold" in st.columns and len(st):
        return float(st.level_threshold.iloc[0])
    return 0.05


def _split_pair_strides(st: pd.DataFrame) -> dict[str, pd.DataFrame]:
    """Per gait (and 'all'): its split pair-strides (|lag| at or above the level threshold), both pairs
    stacked, with ``_pair`` ('pair1'/'pair2') and ``_lag``. A gait uses the strides of steady episodes of
    that gait that carry its label; 'all' uses every stride. Gaits without split pair-strides are left out."""
    every, cut = st, _split_cut(st)
    mine = st[st.episode_steady & (st.gait == st.episode_gait)]
    out = {}
    for g in list(GAITS) + ["all"]:
        d = every if g == "all" else mine[mine.gait == g]
        x = pd.concat([d[np.isfinite(d[lag]) & (d[lag].abs() >= cut)].assign(_lag=lambda y, l=lag: y[l], _pair=pair)
                       for pair, lag in (("pair1", "lag1"), ("pair2", "lag2"))])
        if not x.empty:
            out[g] = x
    return out


def _of_pair(d: pd.DataFrame, column: str) -> np.ndarray:
    """Each stacked pair-stride's own value of ``column`` ('{pair}' in it stands for pair1 or pair2)."""
    return np.where(d._pair == "pair1", d[column.format(pair="pair1")], d[column.format(pair="pair2")])


def window_sensitivity(st: pd.DataFrame) -> str:
    """Per gait and window: how often the sign of the pitch (and of the load difference) in the
    pair's stance matches the direction of the pair's lag, over split pair-strides (|lag| at or above
    the level threshold, 0.05 by default).

    A gait's row uses the strides of steady episodes of that gait that carry its label (so fast
    strides that happen to look like a walk inside a gallop episode do not count as walks); the
    last row uses every stride."""
    if st.empty:
        return "(no strides)\n"
    lines = ["| gait | split pair-strides | " + " | ".join(f"pitch sign, last {w:.0%}" for w in WINDOWS) + " | "
             + " | ".join(f"load sign, last {w:.0%}" for w in WINDOWS) + " |",
             "|---|---|" + "---|" * (2 * len(WINDOWS))]
    for g, d in _split_pair_strides(st).items():
        cells = []
        for kind in ("pitch", "load_diff"):
            for w in WINDOWS:
                col = _of_pair(d, f"{kind}_{{pair}}_w{w}")
                ok = np.isfinite(col)
                # lag > 0 (fore leg first) <-> nose up (pitch < 0) <-> hind leg more loaded (fore - hind < 0)
                agree = ((d._lag.to_numpy() > 0) == (col < 0))[ok]
                cells.append(f"{100 * agree.mean():.0f}%" if ok.any() else "-")
        lines.append(f"| {g} | {len(d)} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def handover_table(st: pd.DataFrame) -> str:
    """Per gait: which leg of a split pair lifts first, and which foot landed last before it.

    Over the split pair-strides (|lag| at or above the level threshold) of steady episodes that
    carry the gait's label, as ``window_sensitivity``; the last row uses every stride. The delay is
    the median time from that touchdown to the lift-off (the swing onset), in s and in strides."""
    if st.empty or "handover_pair1" not in st.columns:
        return "(no strides)\n"
    lines = ["| gait | split pair-strides | fore leg first | last touchdown before the first lift-off: "
             + " / ".join(RELATIONS) + " (the pair's partner) | its median lead [s] | [stride] |", "|---|---|---|---|---|---|"]
    for g, d in _split_pair_strides(st).items():
        x = pd.DataFrame({"first": _of_pair(d, "first_{pair}"), "rel": _of_pair(d, "handover_{pair}"),
                          "delay": _of_pair(d, "handover_delay_{pair}"), "period": d["period"].to_numpy()})
        x = x[x.rel.isin(RELATIONS)]
        if x.empty:
            continue
        shares = " / ".join(f"{100 * (x.rel == r).mean():.0f}%" for r in RELATIONS)
        lines.append(f"| {g} | {len(x)} | {100 * (x['first'] == 'fore').mean():.0f}% | {shares} | "
                     f"{x.delay.median():.3f} | {(x.delay / x.period).median():.2f} |")
    return "\n".join(lines) + "\n"


def _rule_agreement(tilt1: pd.Series, tilt2: pd.Series, gait: pd.Series) -> tuple[int, int]:
    """(strides whose gait is the rule's for their two tilts, strides with both tilts measured)."""
    known = tilt1.isin(STATES) & tilt2.isin(STATES)
    hit = sum(GAIT_TABLE[(a, b)] == g for a, b, g in zip(tilt1[known], tilt2[known], gait[known]))
    return int(hit), int(known.sum())


TILT_THRESHOLDS = (0.0025, 0.005, 0.01, 0.02)  # rad: the level band's half-width, for the sensitivity table


def threshold_sensitivity(st: pd.DataFrame, fb: pd.DataFrame, thresholds=TILT_THRESHOLDS) -> str:
    """How the rule's agreement depends on the tilt threshold (a reading aid, not a re-tuning).

    Strides: every stride of a constant-speed k2 > 0 episode, re-labelled from its late-stance
    pitch. Episodes: the steady ones of ``fb``, tilt = most common over the strides that carry the
    episode's gait, as in the episode table (so the configured threshold's row repeats its share)."""
    if st.empty or fb.empty:
        return "(no strides)\n"
    steady = set(fb[fb.steady.astype(bool)].file)
    lines = ["| tilt threshold [rad] | steady episodes agreeing | strides agreeing |", "|---|---|---|"]
    for th in thresholds:
        t1 = [tilt_state(v, th) for v in st.pitch_pair1]
        t2 = [tilt_state(v, th) for v in st.pitch_pair2]
        d = st.assign(t1=t1, t2=t2)
        hit, n_known = _rule_agreement(d.t1, d.t2, d.gait)
        ep_ok = ep_n = 0
        for f, e in d[d.file.isin(steady) & (d.gait == d.episode_gait)].groupby("file", sort=False):
            m1, m2 = most_common_state(e.t1), most_common_state(e.t2)
            if m1 != "none" and m2 != "none":
                ep_n += 1
                ep_ok += GAIT_TABLE[(m1, m2)] == e.episode_gait.iloc[0]
        lines.append(f"| {th:g} ({np.degrees(th):.2f} deg) | {ep_ok}/{ep_n} ({100 * ep_ok / max(1, ep_n):.0f}%) | "
                     f"{hit}/{n_known} ({100 * hit / max(1, n_known):.0f}%) |")
    return "\n".join(lines) + "\n"


def _fmt(v, digits=2):
    return "-" if v is None or (isinstance(v, float) and not np.isfinite(v)) else f"{v:.{digits}f}"


def _footfalls(g: str, e: pd.DataFrame) -> str:
    """The footfall order gait ``g``'s name implies, and the share of its episodes' strides (those
    in which every foot landed once) whose feet land in that order."""
    if "footfall_match" not in e:
        return "-"
    n = e.footfall_strides.fillna(0)
    share = (e.footfall_match.fillna(0) * n).sum() / max(1, n.sum())
    return f"{FOOTFALL_ORDER[g]}: {100 * share:.0f}% of {int(n.sum())}"


def _diagonality(e: pd.DataFrame) -> str:
    if "diagonality_left" not in e:
        return "-"
    return f"{_fmt(e.diagonality_left.median())} / {_fmt(e.diagonality_right.median())}"


def nine_cells_line(fb: pd.DataFrame, lean: pd.DataFrame) -> str:
    """How many of the nine cells show their predicted gait, without and with the lean probes."""
    def names(cells):
        return ", ".join(GAIT_TABLE[c] for c in sorted(cells, key=list(GAIT_TABLE).index)) or "none"
    plain = cells_with_their_gait(fb)
    line = f"The gait the rule predicts is observed in {len(plain)} of the 9 cells without a push ({names(plain)})"
    if not lean.empty:
        extra = cells_with_their_gait(lean) - plain   # the rule's population: finished, constant speed, k2 > 0
        line += (f"; the lean probes add {len(extra)} ({names(extra)}): {len(plain | extra)} of 9 in all")
    return line + ".\n"


def lean_section(lean: pd.DataFrame) -> str:
    """Markdown for the constant-speed episodes run with a steady push (``perturbation.push``, N,
    + forward: loads the fore feet): per target speed, push and k2 the gaits seen, the body's mean
    pitch and the measured speed, and the 3x3 table of those with k2 > 0. '' if there are none."""
    if lean.empty:
        return ""
    lines = ["Mean pitch positive nose-down. '~': not steady. 'in own cell': steady episodes whose measured "
             "tilts are the cell of their gait (the rule's prediction).", "",
             "| target speed [m/s] | push [N] | k2 [1/N] | episodes | gaits | in own cell | mean pitch [deg] "
             "| measured speed [m/s] |", "|---|---|---|---|---|---|---|---|"]
    for (v, f, k2), e in lean.groupby(["speed_param", "push", "k2"]):
        fine = e[e.status == "ok"]
        names = fine.gait.where(fine.steady.astype(bool), "~" + fine.gait.astype(str))
        gaits = ", ".join(f"{g} x{n}" for g, n in names.value_counts().items())
        if len(fine) < len(e):
            gaits += f", {len(e) - len(fine)} not ok"
        own = "{}/{}".format(*rule_share(e)) if k2 > 0 else "- (no feedback)"
        lines.append(f"| {v:g} | {f:+g} | {k2:g} | {len(e)} | {gaits} | {own} "
                     f"| {_fmt(np.degrees(fine.pitch_mean.mean()))} | {_fmt(fine.speed.min())}-{_fmt(fine.speed.max())} |")
    table = tilt_table_markdown(lean) if (lean.k2 > 0).any() else "(no k2 > 0 episodes)\n"
    return "\n".join(lines) + "\n\n### The 3x3 table of the leaned episodes (k2 > 0)\n\n" + table


def gait_stats(df: pd.DataFrame) -> str:
    """Markdown: per steady gait (constant speed, k2 > 0), figures over the strides of that gait."""
    d = df[(~df.ramp) & (df.k2 > 0) & df.steady.astype(bool) & (df.status == "ok")]
    lines = ["| gait | episodes | seeds | speed range [m/s] | stride period [s] | duty factor | flight fraction "
             "| lag pair1 (RF/LH) | lag pair2 (LF/RH) | leg:body (episodes) | pitch 1x / 2x [deg] "
             "| footfall order as named: strides | diagonality left / right |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for g in GAITS:
        e = d[d.gait == g]
        if e.empty:
            lines.append(f"| {g} | 0 | - | not observed | | | | | | | | | |")
            continue
        rhythm = ", ".join(f"{k} x{n}" for k, n in e.leg_body.value_counts().items())
        lines.append(
            f"| {g} | {len(e)} | {','.join(str(s) for s in sorted(set(e.seed)))} "
            f"| {e.speed.min():.2f}-{e.speed.max():.2f} | {_fmt(e.stride_period.median(), 3)} "
            f"| {_fmt(e.duty_factor.median())} | {_fmt(e.flight_fraction.min())}-{_fmt(e.flight_fraction.max())} "
            f"| {_fmt(e.lag1.median())} | {_fmt(e.lag2.median())} | {rhythm} "
            f"| {_fmt(np.degrees(e.pitch_1x.median()))} / {_fmt(np.degrees(e.pitch_2x.median()))} "
            f"| {_footfalls(g, e)} | {_diagonality(e)} |")
    return "\n".join(lines) + "\n"


def stride_table(st: pd.DataFrame) -> str:
    """3x3 table over strides: rows tilt of pair 1, columns tilt of pair 2, cells = gait counts."""
    if st.empty:
        return "(no strides)\n"
    lines = ["| 1st pair \\ 2nd pair | " + " | ".join(f"2nd {t}" for t in STATES) + " |", "|---|---|---|---|"]
    for t1 in STATES:
        cells = []
        for t2 in STATES:
            c = st[(st.tilt_pair1 == t1) & (st.tilt_pair2 == t2)]
            pred = GAIT_TABLE[(t1, t2)]
            n = len(c)
            hit = int((c.gait == pred).sum())
            top = ", ".join(f"{g} {k}" for g, k in Counter(c.gait).most_common(3))
            cells.append(f"rule: **{pred}**; {hit}/{n} agree; seen: {top or '-'}")
        lines.append(f"| 1st {t1} | " + " | ".join(cells) + " |")
    agree, n_known = _rule_agreement(st.tilt_pair1, st.tilt_pair2, st.gait)
    lines += ["", f"Strides whose gait is the one the rule predicts from the measured tilts: "
                  f"{agree}/{n_known} ({100 * agree / max(1, n_known):.0f}%)."]
    # the mechanism itself: does the sign of each pair's lag follow the sign of its load difference?
    cut = _split_cut(st)
    for pair, lag in (("pair1", "lag1"), ("pair2", "lag2")):
        x = st[np.isfinite(st[lag]) & np.isfinite(st[f"load_diff_{pair}"]) & (st[lag].abs() >= cut)]
        if len(x):
            same = int(((x[lag] > 0) == (x[f"load_diff_{pair}"] < 0)).sum())
            lines.append(f"- {pair}: in {same}/{len(x)} split strides (|lag| >= {cut:g}) the more loaded leg "
                         f"of the pair lifted later (fore-hind load difference sign vs lag sign).")
    return "\n".join(lines) + "\n"


def _ended(ramp: dict) -> str:
    """'fell at t = 0.96 s' for a ramp that did not finish, else ''."""
    return "" if ramp["status"] == "ok" else f"{ramp['status']} at t = {ramp['end_time']:.2f} s"


def ramp_sequences(ramps: list[dict], min_strides: int = 3) -> str:
    lines = []
    for r in sorted(ramps, key=lambda r: (r["k2"], r["ramp_kind"], -r["ramp_accel"], r["seed"])):
        seq = timeline_runs(r["timeline"])
        merged = []  # runs shorter than min_strides become "mixed"; consecutive mixed runs merge
        for x in seq:
            x = list(x) if x[3] >= min_strides else ["mixed", x[1], x[2], x[3]]
            if merged and merged[-1][0] == x[0] == "mixed":
                merged[-1][2], merged[-1][3] = x[2], merged[-1][3] + x[3]
            else:
                merged.append(x)
        text = " -> ".join(f"{g} ({a:.2f}-{b:.2f} m/s, {n} strides)" for g, a, b, n in merged)
        established = established_gaits(r["timeline"])
        text = ("**" + " -> ".join(f"{g} ({a:.2f})" for g, a in established) + "** (gaits held >= 5 strides, "
                "target speed where each set in); stride by stride: " + text) if seq else "no complete stride"
        ended = f" **{_ended(r)}**;" if _ended(r) else ""
        push = f", push {r['push']:+g} N" if r.get("push") else ""
        lines.append(f"- k2 = {r['k2']:g}, {r['ramp_kind']} at {r['ramp_accel']:g} m/s^2 (seed {r['seed']}{push}, "
                     f"`{r['file']}`):{ended} {text}")
    return "\n".join(lines) + "\n"


def ramp_figure_name(r: dict) -> str:
    """fig_ramp_k2-0p07_accel (paper's 0.14 m/s^2, seed 0), else with _a<accel>_s<seed> appended,
    and _<start>-<end> too for a ramp other than the main job's 0.23 <-> 2.7 m/s (so that ramps of
    one seed and rate from different speeds do not share a figure), and _push<N> for a pushed one."""
    name = f"fig_ramp_k2-{r['k2']:g}_{r['ramp_kind']}"
    if not (abs(r["ramp_accel"] - 0.14) < 1e-9 and r["seed"] == 0):
        name += f"_a{r['ramp_accel']:g}_s{r['seed']}"
    start, end = r.get("ramp_start", 0.23), r.get("ramp_end", 2.7)
    if {round(start, 6), round(end, 6)} != {0.23, 2.7}:
        name += f"_{start:g}-{end:g}"
    if r.get("push"):  # pushed ramps of one seed and rate (studies/push_walk.yaml) do not share a figure
        name += f"_push{r['push']:+g}"
    return name.replace(".", "p").replace("+", "")


def _example_window(traces: dict, attrs: dict, gait: str, n_strides: int = 4):
    """Start and end of the first run of n_strides strides of ``gait`` after the warm-up."""
    a = _analysis_config(attrs)
    st = strides(swing_onsets(traces), a.level_threshold, t_from=a.warmup)
    for i in range(len(st) - n_strides + 1):
        if all(s.gait == gait for s in st[i:i + n_strides]):
            return st[i].start, st[i + n_strides - 1].start + st[i + n_strides - 1].period
    return None


def typical_episode(cand: pd.DataFrame) -> pd.Series:
    """The example of a gait: the purest steady episode, then the one nearest the gait's median speed, then the
    first in the sweep's order. The median of an even count lies midway between two episodes, so ties are
    common; they fall to the sweep's order (``cand``'s), not to the file names, which are config hashes and
    change whenever the config schema gains a key. Offsets are compared to 1e-6 m/s for the same reason."""
    purity = cand.gait_strides / cand.strides.clip(lower=1)
    off = (cand.speed - cand.speed.median()).abs().round(6)
    return cand.assign(_p=-purity, _o=off).sort_values(["_p", "_o"], kind="stable").iloc[0]


def set_probes_apart(df: pd.DataFrame, ramps: list[dict]) -> tuple[pd.DataFrame, pd.DataFrame, list[dict], int]:
    """The rows of ``collect`` without the study probes, which no table of the unperturbed model counts.

    Lean probes (a steady push at constant speed, ``perturbation.push`` != 0) test the paper's lean statements
    and are reported on their own (lean.md); a pushed ramp stays (it has no table of its own). Episodes with an
    external pitch damper (``perturbation.pitch_damping``) are left out of everything. Returns (the rows kept,
    constant-speed and ramps; the lean probes; the ramps kept; how many damped episodes were left out)."""
    # collect's rows carry it (episode_params); a summary.csv from before the damper has no such column
    damped = df.pitch_damping.fillna(0.0) != 0 if "pitch_damping" in df else pd.Series(False, index=df.index)
    n_damped, df = int(damped.sum()), df[~damped]
    ramps = [r for r in ramps if not r.get("pitch_damping")]
    pushed = df.push.fillna(0.0) != 0
    return df[~pushed | df.ramp], df[pushed & ~df.ramp], ramps, n_damped


def build_report(name: str, out: str | Path, workers: int = 1) -> Path:
    """The named report of the sweep folder ``out``; ``workers`` processes read its episode files."""
    from gaitsim import figures

    if name == "gait_map":
        return build_gait_map(out)
    if name != "paper":
        raise ValueError(f"unknown report {name!r} (known: paper, gait_map)")
    out = Path(out)
    df, ramps, st = collect(out, workers)
    if df.empty:
        raise ValueError(f"{out}: no readable episode files")
    write_text_atomic(out / "summary.csv", df.to_csv(index=False))
    first_file = df.file.iloc[0]
    df, lean, ramps, n_damped = set_probes_apart(df, ramps)
    st = st[st.file.isin(set(df.file))] if not st.empty else st
    const = df[~df.ramp & (df.status == "ok")]
    fb = const[const.k2 > 0]
    base = const[const.k2 == 0]
    made = []
    if not const.empty:  # a sweep of ramps only has no gait-vs-speed figures
        made += figures.gait_vs_speed(const, out / "fig_gait_vs_speed")
        made += figures.pitch_amplitude_vs_speed(const, out / "fig_pitch_amplitude")
    examples, movies = [], []   # movies: the command that animates each example (gaitsim.animation)
    for g in GAITS:
        cand = fb[(fb.gait == g) & fb.steady.astype(bool)]
        if cand.empty:
            continue
        best = typical_episode(cand)
        traces, attrs = read_episode(out / best.file)
        win = _example_window(traces, attrs, g)
        if win:
            examples.append((f"{g} at {best.speed:.2f} m/s (seed {best.seed})", traces, *win))
            movies.append(f"- {g} at {best.speed:.2f} m/s (seed {best.seed}): `gaitsim animate {out / best.file} "
                          f"--start {win[0]:.2f} --duration {win[1] - win[0]:.2f}`")
    if examples:
        made += figures.gait_gallery(examples, out / "fig_gaits")
    for r in ramps:
        traces, _ = read_episode(out / r["file"])
        title = f"k2 = {r['k2']:g}, {r['ramp_kind']}eration ramp at {r['ramp_accel']:g} m/s^2, seed {r['seed']}"
        if r.get("push"):
            title += f", push {r['push']:+g} N"
        if _ended(r):
            title += f" ({_ended(r)})"
        made += figures.ramp_figure(traces, r["timeline"], title, out / ramp_figure_name(r))
    table_ep = tilt_table_markdown(fb) if not fb.empty else "(no k2 > 0 episodes)\n"
    cells = nine_cells_line(fb, lean)
    table_st = stride_table(st[st.k2 > 0]) if not st.empty else "(no strides)\n"
    sens = window_sensitivity(st[st.k2 > 0]) if not st.empty else "(no strides)\n"
    thr = threshold_sensitivity(st[st.k2 > 0], fb) if not st.empty else "(no strides)\n"
    hand = handover_table(st[st.k2 > 0]) if not st.empty else "(no strides)\n"
    gradient = lag_tilt_gradient_markdown(const)   # k2 > 0 by itself; the k2 = 0 episodes are its control
    write_text_atomic(out / "tilt_table.md", "# 3x3 tilt-to-gait table (k2 > 0, constant speeds)\n\n## Episodes "
                                       "(steady ones; tilt = most common late-stance tilt)\n\n" + table_ep +
                                       cells +
                                       "\n## Strides\n\n" + table_st +
                                       "\n## Which window of the stance explains the lag\n\n" + sens +
                                       f"\n## {GRADIENT_TITLE}\n\n" + gradient +
                                       "\n## What a split pair's first lift-off follows\n\n"
                                       "The foot that landed last before the earlier swing onset of a split "
                                       "pair, seen from the leg that lifts (docs/analysis.md): a landing foot "
                                       "takes load from the others, a source of the pair's load difference "
                                       "besides the body tilt.\n\n" + hand +
                                       "\n## The tilt threshold (sensitivity; the tables above use the "
                                       "configured one)\n\n" + thr)
    stats = gait_stats(df)
    fb_strides = st[st.k2 > 0] if not st.empty else st
    if not fb_strides.empty:
        stats += ("\n## Every stride named twice: by swing onsets and by footfalls\n\n"
                  "All strides after the warm-up of the constant-speed k2 > 0 episodes (steady or not). "
                  "Rows: the name from the CPG's swing onsets (the paper's); columns: the gait whose name "
                  "implies the stride's footfall order (docs/analysis.md); 'other': an order no name implies, "
                  "'none': a foot did not land exactly once.\n\n" + footfall_crosstab(fb_strides))
        stats += ("\n## The names at other level thresholds\n\n"
                  "Steady episodes of each gait (constant speed, k2 > 0) were a pair 'level' below another lag "
                  "threshold than the configured one (same strides and lags, renamed; docs/analysis.md); the last two "
                  "rows: how many of them would sit in their own 3x3 cell, their tilts read over the renamed "
                  "gait's strides, and how many pair-strides lag within 0.005 of the threshold (few: a valley "
                  "of the lag distribution).\n\n"
                  + level_threshold_sensitivity(fb_strides, int(fb_strides.steady_strides.iloc[0]),
                                                configured=float(fb_strides.level_threshold.iloc[0])))
    write_text_atomic(out / "gait_stats.md", stats)
    seq = ramp_sequences(ramps)
    write_text_atomic(out / "ramps.md", seq)
    k0 = Counter(base.gait)
    a = _analysis_config(read_episode(out / first_file)[1])
    lean_md = lean_section(lean)
    if lean_md:
        write_text_atomic(out / "lean.md", "# Lean probes (perturbation.push)\n\n" + lean_md)
    report = [f"# gaitsim paper reproduction: {out}", "",
              f"{len(df) + len(lean)} episodes ({len(const)} constant-speed ok, "
              + (f"{len(lean)} lean probes in lean.md, " if len(lean) else "")
              + f"{len(ramps)} ramps); status counts: {dict(Counter(df.status) + Counter(lean.status))}."
              + (f" {n_damped} episodes run with perturbation.pitch_damping are left out of every table and figure."
                 if n_damped else ""), "",
              "## Without load feedback (k2 = 0)", "",
              f"Gaits of {len(base)} constant-speed episodes: {dict(k0)}; "
              f"steady: {int(base.steady.astype(bool).sum())}.", "",
              "## With load feedback: steady gaits per class", "", stats,
              "## Ramps (gait by stride; runs shorter than 3 strides shown as 'mixed')", "", seq,
              "## The 3x3 table", "", table_ep, cells, "### By stride", "", table_st,
              "### Which part of the pair's stance explains the lag (sign agreement)", "", sens,
              f"### {GRADIENT_TITLE}", "", gradient,
              "### The rule's agreement against the tilt threshold", "", thr,
              f"Thresholds: level if |lag| < {a.level_threshold} stride; tilt from the mean pitch over the last "
              f"{a.late_stance:.0%} of each pair's stance, level if |pitch| < {a.tilt_threshold} rad "
              f"(see docs/analysis.md).", "",
              ] + (["## Lean probes (a steady push on the torso; not in the tables above)", "", lean_md]
                   if lean_md else []) + (
              ["## Movies", "", "The four strides of each gait drawn in `fig_gaits`, as a stick-figure movie "
               "(a GIF beside the episode file; `gaitsim animate --help`):", "", *movies, ""] if movies else []) + [
              "## Figures", ""] + [f"![{p.stem}]({p.name})" for p in made if p.suffix == ".png"]
    write_text_atomic(out / "report.md", "\n".join(report) + "\n")
    return out / "report.md"


def build_gait_map(out: str | Path) -> Path:
    """summary.csv and fig_gait_map (gait over target speed x k2) of a gait-map sweep."""
    from gaitsim import figures

    out = Path(out)
    rows = []
    for f in _episode_files(out):
        try:
            traces, attrs = read_episode(f)
        except EpisodeFileError:
            continue
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            s = summarize(traces, attrs)
        rows.append({"file": f.name, **episode_params(attrs), **{k: v for k, v in s.items() if k != "seed"}})
    df = pd.DataFrame(rows)
    write_text_atomic(out / "summary.csv", df.to_csv(index=False))
    made = figures.gait_map(df[~df.ramp], out / "fig_gait_map")
    table = df[~df.ramp].pivot_table(index="k2", columns="speed_param", values="gait",
                                     aggfunc=lambda g: "/".join(sorted(set(g))))
    md = ["| k2 \\ speed | " + " | ".join(f"{c:g}" for c in table.columns) + " |",
          "|---|" + "---|" * len(table.columns)]
    md += [f"| {k:g} | " + " | ".join(str(v) for v in r.values) + " |" for k, r in table.iterrows()]
    write_text_atomic(out / "gait_map.md", "# Gait map (gaits over seeds)\n\n" + "\n".join(md) + "\n\n"
                                     + "\n".join(f"![{p.stem}]({p.name})" for p in made if p.suffix == ".png") + "\n")
    return out / "gait_map.md"
