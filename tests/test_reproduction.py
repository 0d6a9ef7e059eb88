"""The paper's claims, measured by the simulation itself.

The fast tests run in the default suite (a few seconds each); the ``slow`` ones run the
constant-speed claims over several seeds (``pytest -m slow``, a few minutes on 2 cores).
The full reproduction is ``gaitsim sweep configs/paper.yaml`` (docs/reproduction.md).
"""
import numpy as np
import pytest

from gaitsim import run_episode
from gaitsim.analysis import summarize
from gaitsim.analysis.footfalls import FOOTFALL_ORDER
from gaitsim.analysis.gaits import FAMILY, follows
from gaitsim.config import load_config
from tests.conftest import ROOT

MODEL = ROOT / "configs" / "model.yaml"


def gait(*overrides):
    cfg = load_config(MODEL, ["duration=16", "analysis.warmup=5", *overrides])
    r = run_episode(cfg)
    assert r.status == "ok", r.reason
    return summarize(r.traces, r.attrs())


def test_slow_walk_needs_load_feedback():
    """At 0.23 m/s the same model walks with k2 > 0 and trots with k2 = 0 (same seed, same speed)."""
    with_fb = gait("speed=0.23", "feedback.k2=0.07", "seed=0")
    without = gait("speed=0.23", "feedback.k2=0", "seed=0")
    assert without["gait"] == "trot" and without["steady"]
    assert with_fb["gait"] in ("LS-walk", "DS-walk"), with_fb["gait"]
    assert with_fb["duty_factor"] > 0.5 and with_fb["flight_fraction"] == 0.0   # a walk: no flight
    assert abs(with_fb["lag1"]) >= 0.05 and abs(with_fb["lag2"]) >= 0.05
    # the feet agree with the swing onsets: the walk's footfall order and Hildebrand's diagonality
    assert with_fb["footfall_order"] == FOOTFALL_ORDER[with_fb["gait"]]
    assert (with_fb["diagonality"] < 0.45) if with_fb["gait"] == "LS-walk" else (with_fb["diagonality"] > 0.55)
    assert without["footfall_order"] == FOOTFALL_ORDER["trot"]
    assert abs(without["diagonality"] - 0.5) < 0.05   # measured 0.54: the pairs' hind feet land a little first


def test_fast_gallop_needs_load_feedback():
    """At about 2.1 m/s, k2 > 0 gallops (pairs split in opposite directions, 1:1 body rhythm); k2 = 0 trots."""
    with_fb = gait("speed=2.14", "feedback.k2=0.07", "seed=0")
    without = gait("speed=2.14", "feedback.k2=0", "seed=0")
    assert without["gait"] == "trot"
    assert with_fb["gait"] in ("RT-gallop", "LT-gallop"), with_fb["gait"]
    assert with_fb["lag1"] * with_fb["lag2"] < 0
    assert with_fb["flight_fraction"] > 0.05
    assert with_fb["leg_body"] == "1:1"  # the body pitches once per stride


def test_canter_between_trot_and_gallop_needs_load_feedback():
    """At about 1.5 m/s, k2 > 0 canters: one diagonal pair splits, the other stays in phase; k2 = 0 trots."""
    with_fb = gait("speed=1.6", "feedback.k2=0.07", "seed=0")   # R-canter (seed 4: an L-canter, 0.019 / 0.105)
    without = gait("speed=1.6", "feedback.k2=0", "seed=0")
    assert without["gait"] == "trot"
    assert with_fb["gait"] in ("R-canter", "L-canter") and with_fb["steady"], with_fb["gait"]
    split, level = sorted([abs(with_fb["lag1"]), abs(with_fb["lag2"])], reverse=True)
    assert split >= 0.08 and level < 0.05   # measured 0.122 / 0.024
    assert with_fb["footfall_order"] == FOOTFALL_ORDER[with_fb["gait"]]   # e.g. (LF+RH)-RF-LH
    assert with_fb["flight_fraction"] > 0.05


def test_medium_speed_trots_with_load_feedback():
    row = gait("speed=1.08", "feedback.k2=0.07", "seed=0")
    assert row["gait"] == "trot" and row["steady"]
    assert abs(row["speed"] - 1.1) < 0.2


def test_a_forward_lean_walks_diagonally_only_with_load_feedback():
    """Fast check of the lean mechanism: a 4 N forward push at 0.35 m/s (where the unpushed model trots)
    gives a DS-walk with k2 > 0 and leaves the trot with k2 = 0 (the slow test below checks its tilts)."""
    with_fb = gait("speed=0.35", "perturbation.push=4", "feedback.k2=0.07", "seed=0")
    without = gait("speed=0.35", "perturbation.push=4", "feedback.k2=0", "seed=0")
    assert with_fb["gait"] == "DS-walk" and with_fb["steady"], with_fb["gait"]
    assert without["gait"] == "trot" and without["steady"], without["gait"]


@pytest.mark.slow
@pytest.mark.parametrize("speed", [0.23, 0.46, 1.08, 1.85, 2.4, 2.7])
def test_no_feedback_always_trots(speed):
    for seed in range(4):
        row = gait(f"speed={speed}", "feedback.k2=0", f"seed={seed}", "duration=20")
        assert row["gait"] == "trot", (speed, seed, row["gait"])
        assert abs(row["lag1"]) < 0.05 and abs(row["lag2"]) < 0.05
        assert abs(row["speed"] - speed) < 0.25 * speed


@pytest.mark.slow
def test_both_walks_at_the_same_parameters():
    gaits = {gait("speed=0.23", "feedback.k2=0.07", f"seed={s}", "duration=20")["gait"] for s in range(6)}
    assert {"LS-walk", "DS-walk"} <= gaits, gaits


@pytest.mark.slow
def test_both_gallop_leads_at_the_same_parameters():
    gaits = {gait("speed=2.14", "feedback.k2=0.07", f"seed={s}", "duration=20")["gait"] for s in range(5)}
    assert {"RT-gallop", "LT-gallop"} <= gaits, gaits


@pytest.mark.slow
def test_both_canter_leads_at_the_same_parameters():
    """At 1.55 m/s target 11 of 12 seeds canter (0.5 ms step; seed 3 trots), with both leads by seed."""
    rows = [gait("speed=1.55", "feedback.k2=0.07", f"seed={s}", "duration=20") for s in range(12)]
    steady = {r["gait"] for r in rows if r["steady"]}
    assert {"R-canter", "L-canter"} <= steady, steady
    # and by their feet, (LF+RH)-RF-LH and LF-RH-(RF+LH): every canter in most of its strides, the typical
    # one in nearly all (measured: 0.91-1.0, median 1.0)
    match = [r["footfall_match"] for r in rows if r["steady"] and "canter" in r["gait"]]
    assert min(match) > 0.5 and np.median(match) > 0.9, [(r["gait"], r["footfall_order"]) for r in rows]


@pytest.mark.slow
def test_gallop_holds_near_the_top_speed():
    """At 2.4 m/s target (about 2.38 m/s measured) every seed gallops: no return to canters or trot."""
    rows = [gait("speed=2.4", "feedback.k2=0.07", f"seed={s}", "duration=20") for s in range(4)]
    assert all(r["gait"] in ("RT-gallop", "LT-gallop") and r["steady"] for r in rows), [r["gait"] for r in rows]
    assert all(r["footfall_order"] == FOOTFALL_ORDER[r["gait"]] for r in rows), [r["footfall_order"] for r in rows]
    assert min(r["speed"] for r in rows) > 2.3


@pytest.mark.slow
def test_both_unusual_canters_at_the_top_speed():
    """At 2.7 m/s the paper's two unusual canters appear beside gallops, by seed, at identical parameters."""
    rows = [gait("speed=2.7", "feedback.k2=0.07", f"seed={s}", "duration=20") for s in range(12)]
    steady = {r["gait"] for r in rows if r["steady"]}
    assert {"U-canter-1", "U-canter-2"} <= steady, steady
    assert all(r["flight_fraction"] > 0.3 for r in rows)   # running, not walking


def _families(overrides) -> list[str]:
    """A ramp's gait families in order: runs of >= 3 strides, walk/canter/gallop leads merged
    (unusual canters left out)."""
    from gaitsim.analysis.summary import gait_timeline, timeline_runs
    r = run_episode(load_config(MODEL, overrides))
    assert r.status == "ok", r.reason
    out = []
    for g, _, _, n in timeline_runs(gait_timeline(r.traces, r.attrs())):
        f = FAMILY.get(g)
        if n >= 3 and f and f != "unusual canter" and (not out or out[-1] != f):
            out.append(f)
    return out


@pytest.mark.slow
@pytest.mark.parametrize("accel, duration, seed", [(0.05, 73, 1), (0.14, 39, 1)])   # slow; the paper's rate
def test_ramps_go_through_the_paper_sequence(accel, duration, seed):
    # 13 of the 16 held-out accelerations at 0.14 m/s^2 pass the whole sequence, and main-job seed 1 is one
    # of them; seed 0 goes from the trot into an unusual canter (docs/reproduction.md, section 3)
    """Accelerating walk -> trot -> canter -> gallop, decelerating the reverse, at both ramp rates."""
    up = _families([f"speed={{start: 0.23, end: 2.7, accel: {accel}, hold: 10}}", f"duration={duration}", f"seed={seed}"])
    down = _families([f"speed={{start: 2.7, end: 0.23, accel: {accel}, hold: 10}}", f"duration={duration}", f"seed={seed}"])
    assert follows(up, ["walk", "trot", "canter", "gallop"]), up
    assert follows(down, ["gallop", "canter", "trot", "walk"]), down
    assert up[0] == "walk" and down[-1] == "walk"


@pytest.mark.slow
@pytest.mark.parametrize("seed", [0, 1])
def test_paper_rate_deceleration_ends_in_the_diagonal_sequence_walk(seed):
    """The paper's Fig. 4(b): at -0.14 m/s^2 the deceleration ends in a D-walk (the fore feet loaded by the
    deceleration hold the fore legs in stance: docs/reproduction.md, section 6, gap 5)."""
    from gaitsim.analysis.summary import final_walk, gait_timeline
    r = run_episode(load_config(MODEL, ["speed={start: 2.7, end: 0.23, accel: 0.14, hold: 10}", "duration=39",
                                        f"seed={seed}"]))
    assert r.status == "ok", r.reason
    assert final_walk(gait_timeline(r.traces, r.attrs())) == "DS-walk"


@pytest.mark.slow
def test_a_forward_lean_walks_diagonally_tilted_down_and_only_with_load_feedback():
    """The paper's D-walk "when the center of the body oscillation inclined further forwards": a 4 N forward
    push at 0.35 m/s gives a DS-walk whose body is tilted down over both pairs' stance (its own 3x3 cell; the
    unperturbed DS-walks are nose-up), and the same push without load feedback still trots."""
    from gaitsim.analysis.gaits import GAIT_TABLE
    for s in (0, 1):
        r = gait("speed=0.35", "perturbation.push=4", "feedback.k2=0.07", f"seed={s}", "duration=20")
        assert r["gait"] == "DS-walk" and r["steady"] and r["lag1"] < -0.1, (r["gait"], r["lag1"])
        assert GAIT_TABLE[(r["tilt_pair1"], r["tilt_pair2"])] == "DS-walk", (r["tilt_pair1"], r["tilt_pair2"])
        assert r["load_diff_pair1"] > 0 and r["load_diff_pair2"] > 0   # the fore leg the more loaded one
    r = gait("speed=0.35", "perturbation.push=4", "feedback.k2=0", "seed=0", "duration=20")
    assert r["gait"] == "trot" and r["steady"]


@pytest.mark.slow
def test_a_backward_lean_puts_the_canters_in_their_own_cells():
    """Unperturbed, the canters' in-phase pair sees the opposite tilt and they sit in the gallop cells; leaning
    back by a 1 N push ("leaning backward (R/L-canters)"), they sit in the L-/R-canter cells of the 3x3 table."""
    from gaitsim.analysis.gaits import GAIT_TABLE
    rows = [gait("speed=1.55", "perturbation.push=-1", "feedback.k2=0.07", f"seed={s}", "duration=20") for s in (0, 1, 2)]
    canters = [r for r in rows if r["steady"] and r["gait"] in ("L-canter", "R-canter")]
    assert len(canters) >= 2, [r["gait"] for r in rows]
    assert all(GAIT_TABLE[(r["tilt_pair1"], r["tilt_pair2"])] == r["gait"] for r in canters), \
        [(r["gait"], r["tilt_pair1"], r["tilt_pair2"]) for r in canters]
    plain = gait("speed=1.55", "feedback.k2=0.07", "seed=0", "duration=20")
    assert plain["gait"] in ("L-canter", "R-canter") and plain["steady"], plain["gait"]
    assert GAIT_TABLE[(plain["tilt_pair1"], plain["tilt_pair2"])] != plain["gait"]


def test_both_walks_lift_a_pair_after_the_ipsilateral_foot_lands():   # about 6 s
    """What holds the walks (docs/reproduction.md, gap 4): the leg of a split pair that lifts first
    does so after the foot on its own side has landed, in both walks; the DS-walk's hind leg later
    (0.18 of a stride in the main job) than the LS-walk's fore leg (0.05)."""
    from gaitsim.analysis.events import swing_onsets
    from gaitsim.analysis.gaits import strides
    from gaitsim.analysis.handover import pair_handovers
    leads = {}
    for seed in range(6):
        r = run_episode(load_config(MODEL, ["duration=20", "speed=0.23", "feedback.k2=0.07", f"seed={seed}"]))
        st = [s for s in strides(swing_onsets(r.traces), 0.05, t_from=5.0) if s.gait in ("LS-walk", "DS-walk")]
        for s, h in zip(st, pair_handovers(r.traces, st)):
            for first, rel, delay in h.values():
                leads.setdefault(s.gait, []).append((first, rel, delay / s.period))
        if len(leads) == 2:
            break
    assert set(leads) == {"LS-walk", "DS-walk"}, set(leads)
    for g, first_leg in (("LS-walk", "fore"), ("DS-walk", "hind")):
        rows = leads[g]
        share = np.mean([f == first_leg and rel == "ipsilateral" for f, rel, _ in rows])
        assert share >= 0.95, (g, share, len(rows))
    lead = {g: np.median([x for *_, x in rows]) for g, rows in leads.items()}
    assert lead["LS-walk"] < 0.1 < lead["DS-walk"], lead
