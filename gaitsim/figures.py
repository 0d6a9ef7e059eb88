"""Figures from recorded traces and analysis tables (matplotlib, Agg backend).

Angles are shown in degrees here (data stay in radians). Pitch is positive nose-down, as
in the paper's figures.
"""
from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from gaitsim.analysis.footfalls import stance  # noqa: E402
from gaitsim.analysis.gaits import GAITS  # noqa: E402
from gaitsim.atomic import replacing  # noqa: E402

# Paper's footfall row order (Fig. 3): LF, LH, RF, RH; columns of the data are LF, RF, LH, RH.
ROW_ORDER = (("LF", 0), ("LH", 2), ("RF", 1), ("RH", 3))
LEG_COLOURS = {"LF": "tab:blue", "LH": "tab:cyan", "RF": "tab:red", "RH": "tab:orange"}
GAIT_COLOURS = dict(zip(GAITS + ("none",), plt.get_cmap("tab10").colors))


# what makes two saves of the same figure differ byte for byte: the SVG's date and its random element ids;
# and from one machine to another its glyph outlines, whose ids are the font file's glyph indices (matplotlib's
# own DejaVu Sans and a system's number the minus sign differently, and font_manager may find either). The
# SVG keeps its text as text instead: no outlines, and a figure's labels stay editable in a vector editor.
STABLE_METADATA = {"svg": {"Date": None}, "pdf": {"CreationDate": None}}
SVG_RC = {"svg.hashsalt": "gaitsim", "svg.fonttype": "none"}


def save(fig, path: Path, formats=("png", "svg")) -> list[Path]:
    """Write the figure in each format, atomically (gaitsim.atomic) and reproducibly (the same figure
    gives the same bytes: no date, fixed SVG ids, SVG text as text)."""
    out = []
    for ext in formats:
        p = path.with_suffix("." + ext)
        with replacing(p, sync=False) as tmp, plt.rc_context(SVG_RC):
            fig.savefig(tmp, format=ext, dpi=130, bbox_inches="tight", metadata=STABLE_METADATA.get(ext))
        out.append(p)
    plt.close(fig)
    return out


def _footfalls(ax, t, contact, t0, t1):
    """Stance bars per foot and grey flight: the contact with its impact rebounds filled
    (``footfalls.stance``), so the bars and the shading are the duty and flight the tables report."""
    contact = stance(contact, t)
    sel = (t >= t0) & (t <= t1)
    for row, (leg, j) in enumerate(ROW_ORDER):
        c = contact[sel, j]
        tt = t[sel]
        edges = np.flatnonzero(np.diff(np.r_[0, c.astype(int), 0]))
        bars = [(tt[a], tt[min(b, len(tt) - 1)] - tt[a]) for a, b in zip(edges[::2], edges[1::2])]
        if bars:   # one collection per foot: a ramp has thousands of stances
            ax.broken_barh(bars, (len(ROW_ORDER) - 1 - row - 0.4, 0.8), color=LEG_COLOURS[leg])
    flight = ~contact[sel].any(axis=1)
    if flight.any():
        ax.fill_between(t[sel], -0.5, len(ROW_ORDER) - 0.5, where=flight, color="0.85", step="mid", lw=0)
    ax.set_yticks(range(len(ROW_ORDER)), [leg for leg, _ in ROW_ORDER][::-1])
    ax.set_ylim(-0.5, len(ROW_ORDER) - 0.5)
    ax.set_ylabel("footfalls")


def gait_panel(axes, traces: dict, t0: float, t1: float, title: str):
    """Paper Fig. 3 style: flexor outputs, footfall bars (grey = flight), body pitch; then the feet's
    loads (the input of the feedback, paper Figs. 5-6), clipped at their 99th percentile so that a
    landing's spike does not flatten the stance loads."""
    t = traces["time"]
    sel = (t >= t0) & (t <= t1)
    ax_f, ax_c, ax_p, ax_l = axes
    for leg, j in ROW_ORDER:
        ax_f.plot(t[sel] - t0, traces["cpg/flexor"][sel, j], color=LEG_COLOURS[leg], label=leg, lw=1.2)
    ax_f.set_ylabel("flexor y_f")
    ax_f.set_title(title, fontsize=10, loc="left")
    ax_f.legend(ncol=4, fontsize=7, loc="upper right", frameon=False)
    _footfalls(ax_c, t - t0, traces["legs/contact"], 0, t1 - t0)
    ax_p.plot(t[sel] - t0, np.degrees(traces["body/pitch"][sel]), color="k", lw=1.2)
    ax_p.axhline(0, color="0.6", lw=0.6)
    ax_p.set_ylabel("pitch [deg]\n(+ nose-down)")
    load = traces["legs/load"][sel]
    for leg, j in ROW_ORDER:
        ax_l.plot(t[sel] - t0, load[:, j], color=LEG_COLOURS[leg], lw=1.0)
    top = np.percentile(load, 99) if load.size else 1.0
    ax_l.set_ylim(-0.05 * top, 1.1 * top)
    ax_l.set_ylabel("foot load [N]")
    ax_l.set_xlabel("time [s]")


def gait_gallery(examples: list[tuple[str, dict, float, float]], path: Path) -> list[Path]:
    """One column per gait: (title, traces, t0, t1)."""
    n = len(examples)
    fig, axes = plt.subplots(4, n, figsize=(3.4 * n, 8.0), squeeze=False)
    for k, (title, tr, t0, t1) in enumerate(examples):
        gait_panel(axes[:, k], tr, t0, t1, title)
        if k:
            for ax in axes[:, k]:
                ax.set_ylabel("")
    for row in axes[:3]:   # flexor, footfall and pitch rows share one scale; the loads span 40-130 N by gait
        lo = min(ax.get_ylim()[0] for ax in row)
        hi = max(ax.get_ylim()[1] for ax in row)
        for ax in row:
            ax.set_ylim(lo, hi)
    fig.suptitle("Steady gaits with leg-loading feedback (cf. paper Fig. 3)", fontsize=11)
    fig.tight_layout()
    return save(fig, path)


def ramp_figure(traces: dict, timeline: list[dict], title: str, path: Path) -> list[Path]:
    """Paper Fig. 2/4 style: speed, footfalls, pitch and the gait of each stride over a ramp."""
    t = traces["time"]
    fig, (ax_v, ax_g, ax_c, ax_p) = plt.subplots(4, 1, figsize=(12, 7), sharex=True,
                                                 gridspec_kw={"height_ratios": [1, 0.5, 1.3, 1]})
    ax_v.plot(t, traces["body/speed_target"], color="0.5", label="speed-parameter target")
    if timeline:
        ax_v.plot([r["time"] for r in timeline], [r["speed"] for r in timeline], ".", ms=3, color="k",
                  label="measured (per stride)")
    ax_v.set_ylabel("speed [m/s]")
    ax_v.legend(fontsize=7, frameon=False)
    ax_v.set_title(title, fontsize=10, loc="left")
    seen = []
    for r in timeline:
        g = r["gait"]
        ax_g.axvspan(r["time"], r["time"] + r["period"], color=GAIT_COLOURS.get(g, "0.5"), lw=0)
        if g not in seen:
            seen.append(g)
    ax_g.set_yticks([])
    ax_g.set_ylabel("gait")
    if seen:  # an episode that fell before its first stride has no gait to show
        handles = [plt.Rectangle((0, 0), 1, 1, color=GAIT_COLOURS.get(g, "0.5")) for g in seen]
        ax_g.legend(handles, seen, ncol=min(len(seen), 9), fontsize=7, loc="upper center",
                    bbox_to_anchor=(0.5, -0.1), frameon=False)
    else:
        ax_g.text(0.5, 0.5, "no complete stride", transform=ax_g.transAxes, ha="center", va="center",
                  fontsize=8)
    if len(t):
        _footfalls(ax_c, t, traces["legs/contact"], t[0], t[-1])
    ax_p.plot(t, np.degrees(traces["body/pitch"]), color="k", lw=0.6)
    ax_p.set_ylabel("pitch [deg]\n(+ nose-down)")
    ax_p.set_xlabel("time [s]")
    fig.tight_layout()
    return save(fig, path)


def gait_vs_speed(df, path: Path, panels: str = "k2", title: str = "k2 = {:g} /N") -> list[Path]:
    """Gait of each constant-speed episode against its measured speed, one panel per value of the column
    ``panels`` (k2; or e.g. an engine column for studies/engine_figure.py), titled ``title.format(value)``."""
    values = sorted(df[panels].unique())
    fig, axes = plt.subplots(1, len(values), figsize=(5.5 * len(values), 4), squeeze=False, sharey=True)
    order = list(GAITS) + ["none"]
    for ax, value in zip(axes[0], values):
        d = df[df[panels] == value]
        for steady, marker in ((True, "o"), (False, "x")):
            e = d[d["steady"].astype(bool) == steady]
            y = [order.index(g) if g in order else len(order) - 1 for g in e["gait"]]
            jitter = np.random.default_rng(0).uniform(-0.15, 0.15, len(y))
            ax.scatter(e["speed"], np.array(y) + jitter, marker=marker, s=22,
                       c=[GAIT_COLOURS.get(g, "0.5") for g in e["gait"]],
                       label="steady" if steady else "not steady (longest run shown)")
        ax.set_yticks(range(len(order)), order)
        ax.set_xlabel("measured speed [m/s]")
        ax.set_title(title.format(value), fontsize=10)
        ax.grid(alpha=0.3)
        marks = [plt.Line2D([], [], ls="", marker=m, color="0.4") for m in ("o", "x")]
        # neutral markers (the points are coloured by gait); the top-left corner is empty in both panels
        ax.legend(marks, ["steady", "not steady (longest run shown)"], fontsize=7, loc="upper left")
    fig.tight_layout()
    return save(fig, path)


def pitch_amplitude_vs_speed(df, path: Path) -> list[Path]:
    """Half peak-to-peak pitch oscillation against speed (paper Fig. 2: large at low and high speed),
    and, without load feedback, its once- and twice-per-stride parts (the paper's 1:1 and 1:2)."""
    fig, (ax, hx) = plt.subplots(1, 2, figsize=(10, 3.6))
    for k2, d in df.groupby("k2"):
        d = d.sort_values("speed")
        ax.plot(d["speed"], np.degrees(d["pitch_amplitude"]), "o", ms=4, label=f"k2 = {k2:g}")
    ax.set_ylabel("pitch amplitude [deg]")
    d = df[df["k2"] == 0].sort_values("speed")
    hx.plot(d["speed"], np.degrees(d["pitch_2x"]), "o", ms=4, color="C0", label="twice per stride (1:2)")
    hx.plot(d["speed"], np.degrees(d["pitch_1x"]), "^", ms=4, color="C3", label="once per stride (1:1)")
    hx.set_title("k2 = 0: pitch per stride harmonic" + ("" if len(d) else " (no k2 = 0 episode)"), fontsize=9)
    hx.set_ylabel("harmonic amplitude [deg]")
    for a in (ax, hx):
        a.set_xlabel("measured speed [m/s]")
        a.legend(fontsize=8)
        a.grid(alpha=0.3)
    fig.tight_layout()
    return save(fig, path)


def gait_map(df, path: Path, rows: str = "k2", row_label: str = "k2 [1/N]", mark: str | None = None,
             title: str = "Gait map") -> list[Path]:
    """Gait by colour over target speed (columns) x ``rows`` (default k2), each cell split into its
    seeds; hatched = not steady. ``mark``: a boolean column; a dot on the seeds where it holds."""
    speeds = sorted(df["speed_param"].unique())
    levels = sorted(df[rows].unique())
    fig, ax = plt.subplots(figsize=(11, 4.8))
    for (sp, lv), d in df.groupby(["speed_param", rows]):
        i, j = speeds.index(sp), levels.index(lv)
        d = d.sort_values("seed")
        n = len(d)
        for k, (_, r) in enumerate(d.iterrows()):
            g = r["gait"] if r["status"] == "ok" else "none"
            ax.add_patch(plt.Rectangle((i - 0.5 + k / n, j - 0.5), 1 / n, 1, color=GAIT_COLOURS.get(g, "0.5"),
                                       hatch=None if bool(r["steady"]) else "///", ec="white", lw=0.3))
            if r["status"] != "ok":
                ax.text(i - 0.5 + (k + 0.5) / n, j, "x", ha="center", va="center", fontsize=6)
            elif mark is not None and bool(r[mark]):
                ax.plot(i - 0.5 + (k + 0.5) / n, j, "o", color="black", ms=2)
    ax.set_xlim(-0.5, len(speeds) - 0.5)
    ax.set_ylim(-0.5, len(levels) - 0.5)
    ax.set_xticks(range(len(speeds)), [f"{v:.2f}" for v in speeds], rotation=90, fontsize=7)
    ax.set_yticks(range(len(levels)), [f"{v:g}" for v in levels])
    ax.set_xlabel("target speed [m/s] (selects the speed parameters)")
    ax.set_ylabel(row_label)
    seen = [g for g in list(GAITS) + ["none"] if g in set(df["gait"])]
    ax.legend([plt.Rectangle((0, 0), 1, 1, color=GAIT_COLOURS[g]) for g in seen], seen, ncol=len(seen),
              fontsize=7, loc="upper center", bbox_to_anchor=(0.5, 1.12), frameon=False)
    note = "; dot: in its own 3x3 cell" if mark is not None else ""
    ax.set_title(f"{title} (hatched: not steady; x: fell or diverged{note})", fontsize=9, loc="left", y=1.1)
    fig.tight_layout()
    return save(fig, path)
