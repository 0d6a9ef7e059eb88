"""A stick-figure animation of a recorded episode (as the paper's Supplementary Movie 1), from its file alone.

The torso, hips and feet are placed by ``gaitsim.analysis.kinematics`` (from the traces and the URDF the
file carries; they match Bullet's own positions); a foot is filled while ``legs/contact``. Left and right legs share the sagittal plane, so the right ones are dashed. Below the
body the footfalls of the shown window run in the paper's row order (LF, LH, RF, RH) with a cursor, and
the gait of the current stride is named (the swing-onset name of ``gait_timeline``).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from gaitsim import LEGS
from gaitsim.analysis.kinematics import foot_positions, hip_positions, skeleton_of, to_world
from gaitsim.atomic import replacing


class AnimationError(ValueError):
    """A request that cannot be drawn (a window outside the episode, an unknown output format)."""


def _writer(out: Path, fps: int):
    from matplotlib import animation
    if out.suffix.lower() == ".gif":
        return animation.PillowWriter(fps=fps)
    if out.suffix.lower() == ".mp4":
        if not animation.writers.is_available("ffmpeg"):
            raise AnimationError(f"{out}: writing .mp4 needs ffmpeg on the PATH; write a .gif instead")
        return animation.FFMpegWriter(fps=fps)
    raise AnimationError(f"{out}: unknown movie format {out.suffix!r}, expected .gif or .mp4")


def window(time: np.ndarray, start: float | None, duration: float) -> tuple[float, float]:
    """The shown window [t0, t1]: from ``start`` (default: the episode's last ``duration`` s)."""
    if not duration > 0:
        raise AnimationError(f"duration {duration:g} s: expected a positive time")
    t_end = float(time[-1])
    t0 = max(float(time[0]), t_end - duration) if start is None else float(start)
    if not time[0] <= t0 < t_end:
        raise AnimationError(f"start {t0:g} s is outside the episode's {time[0]:g}-{t_end:g} s")
    return t0, min(t0 + duration, t_end)


def animate(path: str | Path, out: str | Path, start: float | None = None, duration: float = 2.0,
            fps: int = 25, slowdown: float = 4.0, dpi: int = 100) -> Path:
    """Write a movie of episode file ``path`` to ``out`` (.gif; .mp4 with ffmpeg), atomically.

    ``duration`` s of simulation from ``start`` (default: the last ``duration`` s), played ``slowdown``
    times slower than real time at ``fps`` frames per second. Returns ``out``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib import animation

    from gaitsim.analysis import gait_timeline
    from gaitsim.analysis.footfalls import stance
    from gaitsim.figures import LEG_COLOURS, ROW_ORDER
    from gaitsim.record import read_episode

    out = Path(out)
    if not slowdown > 0 or not fps >= 1 or not dpi >= 10:
        raise AnimationError(f"fps {fps}, slowdown {slowdown:g}, dpi {dpi}: expected fps >= 1, slowdown > 0, dpi >= 10")
    writer = _writer(out, fps)
    traces, attrs = read_episode(path)
    time = traces["time"]
    t0, t1 = window(time, start, duration)
    sk = skeleton_of(attrs)
    hips, feet = hip_positions(traces, sk), foot_positions(traces, sk)
    contact = traces["legs/contact"].astype(bool)
    on_ground = stance(contact, time)
    n_frames = max(1, int(round((t1 - t0) * fps * slowdown)))
    frame_times = t0 + np.arange(n_frames) / (fps * slowdown)
    rows = np.searchsorted(time, frame_times).clip(0, len(time) - 1)
    timeline = gait_timeline(traces, attrs)
    starts = np.array([r["time"] for r in timeline])

    fig, (ax, ax_f) = plt.subplots(2, 1, figsize=(7, 4.2), gridspec_kw={"height_ratios": [3, 1]})
    fig.subplots_adjust(left=0.08, right=0.98, top=0.9, bottom=0.12, hspace=0.35)
    ax.set_aspect("equal")
    ax.set_ylim(-0.02, float(np.max(hips[..., 1])) + 0.08)
    ax.set_yticks([])
    ax.set_xlabel("x [m] (camera follows the torso)")
    ax.axhline(0, color="0.3", lw=1)
    for marker_x in np.arange(np.floor(traces["body/x"].min() * 10) / 10, traces["body/x"].max() + 1, 0.1):
        ax.plot([marker_x, marker_x], [-0.02, 0], color="0.5", lw=0.8)
    torso, = ax.plot([], [], color="k", lw=4, solid_capstyle="round")
    legs, dots = {}, {}
    for j, leg in enumerate(LEGS):
        style = "-" if leg.startswith("L") else "--"
        legs[leg], = ax.plot([], [], style, color=LEG_COLOURS[leg], lw=2, label=leg)
        dots[leg], = ax.plot([], [], "o", color=LEG_COLOURS[leg], ms=6)
    ax.legend(loc="upper right", ncol=4, fontsize=7, frameon=False)
    title = ax.set_title("", fontsize=9)

    sel = (time >= t0) & (time <= t1)
    for row, (leg, j) in enumerate(ROW_ORDER):
        ax_f.fill_between(time[sel], row - 0.4, row + 0.4, where=on_ground[sel, j], color=LEG_COLOURS[leg],
                          step="mid", lw=0)
    ax_f.set_yticks(range(len(ROW_ORDER)), [leg for leg, _ in ROW_ORDER], fontsize=7)
    ax_f.set_ylim(len(ROW_ORDER) - 0.5, -0.5)
    ax_f.set_xlim(t0, t1)
    ax_f.set_xlabel("time [s]  (bars: foot on the ground)")
    cursor = ax_f.axvline(t0, color="k", lw=1)
    half = sk.torso_length / 2

    def draw(k: int):
        i = rows[k]
        x, z, p = traces["body/x"][i], traces["body/z"][i], traces["body/pitch"][i]
        cx, cz = sk.torso_centre
        ex, ez = to_world(x, z, p, np.array([cx - half, cx + half]), np.array([cz, cz]))
        torso.set_data(ex, ez)
        for j, leg in enumerate(LEGS):
            legs[leg].set_data([hips[i, j, 0], feet[i, j, 0]], [hips[i, j, 1], feet[i, j, 1]])
            dots[leg].set_data([feet[i, j, 0]], [feet[i, j, 1]])
            dots[leg].set_markerfacecolor(LEG_COLOURS[leg] if contact[i, j] else "white")
        ax.set_xlim(x - 0.45, x + 0.45)
        cursor.set_xdata([time[i], time[i]])
        s = np.searchsorted(starts, time[i], side="right") - 1
        gait = timeline[s]["gait"] if s >= 0 and time[i] < starts[s] + timeline[s]["period"] else "-"
        title.set_text(f"t = {time[i]:.2f} s   target {traces['body/speed_target'][i]:.2f} m/s   "
                       f"vx {traces['body/vx'][i]:.2f} m/s   pitch {np.degrees(p):+.1f} deg   stride: {gait}"
                       f"   ({slowdown:g}x slower)")
        return [torso, cursor, title, *legs.values(), *dots.values()]

    movie = animation.FuncAnimation(fig, draw, frames=len(frame_times), blit=False)
    out.parent.mkdir(parents=True, exist_ok=True)
    try:
        with replacing(out, sync=False, suffix=out.suffix) as tmp:   # the writer reads the format off the suffix
            movie.save(tmp, writer=writer, dpi=dpi)
    finally:
        plt.close(fig)
    return out
