"""studies/decel_history_figure.py: the walk a deceleration ends in, and its slow trot's lags."""
import sys

from tests.conftest import ROOT

sys.path.insert(0, str(ROOT / "studies"))
import decel_history_figure as dh  # noqa: E402


def _strides(*runs):
    """A timeline from (gait, n strides, target speed of the first, lag) runs, speed falling 0.05 per stride."""
    out, v = [], None
    for gait, n, v0, lag in runs:
        v = v0
        for _ in range(n):
            out.append({"gait": gait, "speed_target": v, "lag1": lag, "lag2": lag + 0.01})
            v -= 0.05
    return out


def test_final_walk_is_the_last_run_of_three_or_more_walk_strides():
    tl = _strides(("trot", 5, 1.0, -0.04), ("DS-walk", 3, 0.5, -0.09), ("LS-walk", 2, 0.35, 0.2))
    assert dh.final_walk(tl) == "DS-walk"            # the 2-stride LS run is too short
    assert dh.final_walk(_strides(("trot", 4, 1.0, 0.0))) == "none"


def test_trot_lags_keep_trot_strides_below_the_speed_and_average_the_pairs():
    tl = [{"gait": g, "speed_target": v, "lag1": lag, "lag2": lag + 0.01}
          for g, v, lag in [("trot", 1.2, -0.03), ("trot", 1.05, -0.03), ("R-canter", 1.0, 0.1), ("trot", 0.9, 0.01)]]
    v, lag = dh.trot_lags(tl, below=1.1)
    assert list(v) == [1.05, 0.9]                    # the 1.2 m/s trot and the canter stride left out
    assert abs(lag[0] - (-0.025)) < 1e-12 and abs(lag[1] - 0.015) < 1e-12


def test_figure_draws_one_panel_per_start_or_per_push(tmp_path, monkeypatch):
    """--by start: a panel per (start speed, rate); --by push: a panel per (k2, push), titled with both."""
    import gaitsim.figures as gf
    lags = dh.trot_lags(_strides(("trot", 6, 1.0, -0.03)))
    rows = [{"ramp_start": 1.85, "ramp_accel": 0.14, "k2": k2, "push": push, "walk": walk, "lags": lags}
            for k2, push, walk in [(0.07, 0.0, "LS-walk"), (0.07, 1.0, "DS-walk"), (0.08, 0.0, "DS-walk")]]
    titles, save = [], gf.save
    monkeypatch.setattr(gf, "save", lambda fig, path: (titles.append([ax.get_title() for ax in fig.axes]),
                                                       save(fig, path))[1])
    dh.figure(rows, tmp_path / "by_start")
    paths = dh.figure(rows, tmp_path / "by_push", by="push")
    assert len(titles[0]) == 1 and titles[0][0].endswith("LS-walk 1, DS-walk 2")
    assert [t.split("\n")[0] for t in titles[1]] == [
        "k2 = 0.07 /N, push +0 N", "k2 = 0.07 /N, push +1 N", "k2 = 0.08 /N, push +0 N"]
    assert all(p.exists() for p in paths)
