"""The paper report builds from a (tiny) sweep: tables and figures exist and say what they should."""
from pathlib import Path

import pandas as pd
import pytest

from gaitsim.sweep import run_sweep
from tests.conftest import ROOT


def paper_report(tmp_path, duration: float, sweep: str):
    """Run a tiny `report: paper` sweep on the shipped model; return its folder and summary table."""
    cfg = tmp_path / "tiny.yaml"
    cfg.write_text(f"base: {ROOT / 'configs' / 'model.yaml'}\nreport: paper\nduration: {duration}\n"
                   "analysis: {warmup: 1.0, steady_strides: 3}\nsweep:\n" + sweep)
    out = tmp_path / "out"
    run_sweep(cfg, out=out, workers=1, executor="serial")
    return out, pd.read_csv(out / "summary.csv")


def test_tiny_paper_sweep_builds_the_report(tmp_path):
    out, summary = paper_report(tmp_path, 4, """
  - grid: {speed: [0.25, 2.27], feedback.k2: [0.0, 0.07]}
  - set: {duration: 6}
    grid:
      feedback.k2: [0.07]
      speed: [{start: 0.5, end: 2.5, accel: 0.5, hold: 1}]
""")
    assert len(summary) == 5 and set(summary.k2) == {0.0, 0.07}
    assert summary.ramp.sum() == 1
    for name in ("report.md", "tilt_table.md", "gait_stats.md", "ramps.md", "fig_gait_vs_speed.png",
                 "fig_pitch_amplitude.png", "fig_ramp_k2-0p07_accel_a0p5_s0_0p5-2p5.png"):
        assert (out / name).stat().st_size > 0, name
    table = (out / "tilt_table.md").read_text()
    assert "rule:" in table
    hand = table.split("## What a split pair's first lift-off follows")[1].split("\n## ")[0]
    assert "| all |" in hand, hand   # the 0.25 m/s k2 > 0 episode has split pairs
    # the threshold-sensitivity row at the configured threshold (0.005 rad) repeats the episode share
    share = table.split("predicts from the measured tilts: ")[1].split(";")[0]  # 'k/n (p%', before the interval
    assert "Wilson interval" in table
    assert f"| 0.005 (0.29 deg) | {share}) |" in table, share
    assert "k2 = 0.07, accel" in (out / "ramps.md").read_text()
    # every stride named twice: the cross-table's rows add up to the k2 > 0 constant-speed strides
    stats = (out / "gait_stats.md").read_text()
    cross = stats.split("## Every stride named twice")[1].split("\n## ")[0]
    rows = [line.split("|") for line in cross.splitlines() if line.startswith("| ") and "by swing onsets" not in line]
    assert rows and all(sum(int(c) for c in r[2:-3]) == int(r[-3]) for r in rows), rows
    fb = summary[(summary.k2 > 0) & ~summary.ramp]
    assert sum(int(r[-3]) for r in rows) == fb.strides.sum()
    # the level-threshold table's configured column repeats the episodes' own steady gaits
    sens = stats.split("## The names at other level thresholds")[1]
    head = next(line for line in sens.splitlines() if line.startswith("| gait"))
    col = [c.strip() for c in head.split("|")].index("0.05 (configured)")
    for line in sens.splitlines():
        cells = [c.strip() for c in line.split("|")]
        if len(cells) > col and cells[1] in set(fb.gait):
            assert int(cells[col]) == int((fb.steady & (fb.gait == cells[1])).sum()), line
    assert (out / "fig_gait_vs_speed.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    # each gait drawn in fig_gaits gets the command that animates its strides, on a file that is there
    movies = (out / "report.md").read_text().split("## Movies")[1].split("\n## ")[0]
    commands = [line.split("`")[1].split() for line in movies.splitlines() if line.startswith("- ")]
    assert (out / "fig_gaits.png").exists() and commands
    for cmd in commands:
        assert cmd[:2] == ["gaitsim", "animate"] and Path(cmd[2]).is_file(), cmd
        start, duration = float(cmd[cmd.index("--start") + 1]), float(cmd[cmd.index("--duration") + 1])
        assert start >= 1.0 and duration > 0, cmd   # after the warm-up

    # the same report read by 2 processes, into a copy of the folder: every table and figure byte for
    # byte the same (the figures carry no date and fixed SVG ids), report.md but for the folder's name
    import shutil
    from gaitsim.report import build_report
    again = tmp_path / "again"
    shutil.copytree(out, again)
    def made_in(folder):   # what the report writes (the manifest is the sweep's)
        return sorted(p.name for p in folder.iterdir() if p.suffix in (".md", ".csv", ".png", ".svg")
                      and p.name != "manifest.csv")
    made = made_in(out)
    for name in made:
        (again / name).unlink()
    build_report("paper", again, workers=2)
    assert made_in(again) == made
    assert not [p.name for p in again.iterdir() if p.name.endswith(".tmp")]
    for name in made:
        first, second = (out / name).read_bytes(), (again / name).read_bytes()
        if name == "report.md":
            first = first.replace(str(out).encode(), b"FOLDER")
            second = second.replace(str(again).encode(), b"FOLDER")
        assert first == second, name


def test_report_survives_a_ramp_that_falls_before_its_first_stride(tmp_path):
    out, summary = paper_report(tmp_path, 2, """
  - grid: {speed: [1.14], feedback.k2: [0.07]}
  - set: {termination.min_height: 0.5}
    grid:
      feedback.k2: [0.07]
      speed: [{start: 2.5, end: 0.5, accel: 0.5, hold: 1}]
""")
    assert summary[summary.ramp].status.tolist() == ["fell"]
    assert (out / "fig_ramp_k2-0p07_decel_a0p5_s0_2p5-0p5.png").stat().st_size > 0
    assert "**fell at t = 0.00 s**; no complete stride" in (out / "ramps.md").read_text()


def test_report_of_ramps_only(tmp_path):
    out, summary = paper_report(tmp_path, 3, """
  - grid:
      feedback.k2: [0.07]
      speed: [{start: 1.0, end: 1.5, accel: 0.5, hold: 1}]
""")
    assert summary.ramp.all()
    assert "k2 = 0.07, accel" in (out / "ramps.md").read_text()
    assert (out / "report.md").stat().st_size > 0 and not (out / "fig_gait_vs_speed.png").exists()


def test_ramp_figures_of_one_seed_and_rate_from_different_speeds_do_not_collide():
    from gaitsim.report import ramp_figure_name
    base = {"k2": 0.07, "ramp_kind": "decel", "ramp_accel": 0.14, "seed": 0}
    assert ramp_figure_name({**base, "ramp_start": 2.7, "ramp_end": 0.23}) == "fig_ramp_k2-0p07_decel"
    names = {ramp_figure_name({**base, "ramp_start": v, "ramp_end": 0.23}) for v in (1.08, 1.48, 2.7)}
    assert len(names) == 3, names
    pushed = {ramp_figure_name({**base, "ramp_start": 2.7, "ramp_end": 0.23, "push": f}) for f in (0.0, 1.0, -1.0)}
    assert len(pushed) == 3, pushed


def test_leaned_episodes_are_reported_apart_from_the_model(tmp_path):
    """A pushed episode is a probe of the lean, not the model: it goes to lean.md and stays out of
    the 3x3 table, the gait statistics and the figures of the unperturbed episodes."""
    out, summary = paper_report(tmp_path, 4, """
  - grid: {speed: [0.35], feedback.k2: [0.0, 0.07], perturbation.push: [0.0, 4.0]}
""")
    assert len(summary) == 4 and set(summary.push) == {0.0, 4.0}
    lean = (out / "lean.md").read_text()
    assert "| 0.35 | +4 | 0 | 1 |" in lean and "| 0.35 | +4 | 0.07 | 1 |" in lean
    assert "The 3x3 table of the leaned episodes" in lean
    n_unpushed_fb = int(((summary.push == 0) & (summary.k2 > 0) & summary.steady).sum())
    share = (out / "tilt_table.md").read_text().split("predicts from the measured tilts: ")[1].split(" ")[0]
    assert share.endswith(f"/{n_unpushed_fb}"), share
    report = (out / "report.md").read_text()
    assert "Lean probes" in report
    assert "4 episodes (2 constant-speed ok, 2 lean probes in lean.md, 0 ramps)" in report   # every file counted


def test_pitch_damped_episodes_are_left_out_of_the_report_and_said_so(tmp_path):
    """perturbation.pitch_damping is a study probe: summary.csv lists the episode, no table or figure counts it."""
    out, summary = paper_report(tmp_path, 4, """
  - grid: {speed: [0.35], feedback.k2: [0.07], perturbation.pitch_damping: [0.0, 1.0]}
""")
    assert len(summary) == 2 and set(summary.pitch_damping) == {0.0, 1.0}
    report = (out / "report.md").read_text()
    assert "1 episodes (1 constant-speed ok, 0 ramps)" in report
    assert "1 episodes run with perturbation.pitch_damping are left out of every table and figure." in report
    n_fb = int(((summary.pitch_damping == 0) & summary.steady).sum())
    share = (out / "tilt_table.md").read_text().split("predicts from the measured tilts: ")[1].split(" ")[0]
    assert share.endswith(f"/{n_fb}"), share


def test_report_of_episodes_without_a_whole_stride(tmp_path):
    """2 s with a 1 s warm-up at 0.35 m/s leaves one stride: no figure can be measured, yet every column is there
    (empty) and the report builds."""
    out, summary = paper_report(tmp_path, 2, """
  - grid: {speed: [0.35], feedback.k2: [0.07]}
""")
    assert (summary.gait == "none").all() and summary.pitch_amplitude.isna().all() and "tilt_pair1" in summary
    assert (out / "report.md").exists() and (out / "fig_pitch_amplitude.png").exists()


def test_gait_example_is_the_purest_then_most_typical_episode():
    from gaitsim.report import typical_episode
    cand = pd.DataFrame({"file": ["a.h5", "b.h5", "c.h5", "d.h5"], "speed": [0.4, 1.1, 1.4, 1.0],
                         "strides": [60, 60, 60, 60], "gait_strides": [60, 60, 60, 50]})
    assert typical_episode(cand).file == "b.h5"          # pure, and nearest the median speed (1.05)
    assert typical_episode(cand.iloc[[0, 3]]).file == "a.h5"   # purity first
    # two pure episodes midway from the median of four (the main job's DS-walks at 0.23 m/s): the first in the
    # sweep's order, whatever their file names (hashes of the config, which a new config key changes)
    walks = pd.DataFrame({"file": ["z.h5", "y.h5", "x.h5", "a.h5"], "speed": [0.229791, 0.229630, 0.229866, 0.229851],
                          "strides": [25, 24, 24, 25], "gait_strides": [25, 24, 24, 25]})
    assert typical_episode(walks).file == "z.h5"
    assert typical_episode(walks.iloc[[3, 1, 2, 0]]).file == "a.h5"


def test_gait_example_window_may_use_the_last_strides():
    """An episode with exactly four strides of a gait after the warm-up still gives its example."""
    from gaitsim.analysis import strides
    from gaitsim.analysis.events import swing_onsets
    from gaitsim.report import _example_window
    from tests.test_analysis import IDEAL, synthetic_swing
    t, sw = synthetic_swing(IDEAL["trot"], seconds=8.0)   # LF onsets at 5.4, 6.0, ..., 7.8 after 5 s
    traces = {"time": t, "legs/swing": sw}
    attrs = {"config": "analysis: {warmup: 5.0}"}
    assert len(strides(swing_onsets(traces), 0.05, t_from=5.0)) == 4
    assert _example_window(traces, attrs, "trot", n_strides=4) == pytest.approx((5.4, 7.8), abs=0.003)
    assert _example_window(traces, attrs, "trot", n_strides=5) is None


def test_report_without_load_feedback_episodes(tmp_path):
    """A sweep of k2 = 0 episodes only: no k2 > 0 strides to cross-tabulate, and no crash for it."""
    out, summary = paper_report(tmp_path, 3, """
  - grid: {speed: [1.08], feedback.k2: [0.0]}
""")
    assert (summary.k2 == 0).all()
    stats = (out / "gait_stats.md").read_text()
    assert "| trot | 0 |" in stats and "Every stride named twice" not in stats


def test_lean_probes_and_damped_episodes_are_set_apart_from_the_tables():
    """set_probes_apart: a pushed constant-speed episode is a lean probe, a pushed ramp stays, a damped one goes."""
    from gaitsim.report import set_probes_apart
    df = pd.DataFrame({"file": list("abcde"), "ramp": [False, False, True, False, True],
                       "push": [0.0, 1.0, 1.0, None, 0.0], "pitch_damping": [None, 0.0, 0.0, 2.0, 0.0]})
    ramps = [{"file": "c", "pitch_damping": 0.0}, {"file": "e"}, {"file": "f", "pitch_damping": 2.0}]
    kept, lean, ramps_kept, n_damped = set_probes_apart(df, ramps)
    assert list(kept.file) == ["a", "c", "e"] and list(lean.file) == ["b"]
    assert n_damped == 1 and [r["file"] for r in ramps_kept] == ["c", "e"]
