"""The control law, driven with fake sensors (no physics engine)."""
import pytest

from gaitsim.config import config_from_dict
from gaitsim.controller import ControllerState, Sensors, control_params, control_step
from gaitsim.cpg import CPGState


def sensors(hip=0.0, load=0.0, length=0.13):
    z4 = (0.0,) * 4
    return Sensors(0.0, 0.2, 0.0, 0.0, 0.0, (hip,) * 4, z4, (length,) * 4, z4, (load,) * 4, (load > 0,) * 4)


def flexor_after(k2, load, steps=50):
    cfg = config_from_dict({"feedback": {"k2": k2}})
    p = control_params(cfg, 1.1)
    st = ControllerState(CPGState((0.5,) * 4, (0.0,) * 4, (0.0,) * 4, (0.0,) * 4), (0.0,) * 4)
    for _ in range(steps):
        st, cmd = control_step(st, sensors(hip=-0.5, load=load), p, 0.001)
    return st.cpg.uf[0]


def test_load_feedback_inhibits_flexor():
    assert flexor_after(0.08, 17.0) < flexor_after(0.0, 17.0) - 0.5
    assert flexor_after(0.08, 0.0) == flexor_after(0.0, 0.0)  # unloaded: no effect


def test_pd_follows_phase():
    cfg = config_from_dict({})
    p = control_params(cfg, 1.1)
    stance = ControllerState(CPGState((1.0,) * 4, (-1.0,) * 4, (0.0,) * 4, (0.0,) * 4), (0.0,) * 4)
    _, cmd = control_step(stance, sensors(hip=0.0, length=0.10), p, 0.001)
    assert cmd.swing == (False,) * 4
    assert all(t < 0 for t in cmd.hip_torque)     # stance target -0.438 rad: push the leg back
    assert all(f > 0 for f in cmd.knee_force)     # extend towards 0.190 m
    swing = ControllerState(CPGState((-1.0,) * 4, (1.0,) * 4, (0.0,) * 4, (0.0,) * 4), (0.0,) * 4)
    _, cmd = control_step(swing, sensors(hip=0.0, length=0.15), p, 0.001)
    assert cmd.swing == (True,) * 4
    assert all(t > 0 for t in cmd.hip_torque)     # swing target +1.312 rad: forward
    assert all(f < 0 for f in cmd.knee_force)     # retract towards 0.117 m


def test_a_push_only_stance_leg_never_pulls_and_the_swing_leg_still_does():
    """pd.stance_push_only clips the stance knee force at 0 N: a leg stretched past its stance length
    (or extending fast) is not pulled back; the swing leg's retraction is untouched."""
    stance = ControllerState(CPGState((1.0,) * 4, (-1.0,) * 4, (0.0,) * 4, (0.0,) * 4), (0.0,) * 4)
    swing = ControllerState(CPGState((-1.0,) * 4, (1.0,) * 4, (0.0,) * 4, (0.0,) * 4), (0.0,) * 4)
    for push_only in (False, True):
        p = control_params(config_from_dict({"pd": {"stance_push_only": push_only}}), 1.1)
        _, long_stance = control_step(stance, sensors(length=0.20), p, 0.001)     # 1 cm past 0.190 m
        _, short_stance = control_step(stance, sensors(length=0.15), p, 0.001)
        _, swung = control_step(swing, sensors(length=0.15), p, 0.001)
        assert all(f == 0.0 for f in long_stance.knee_force) if push_only else all(f < 0 for f in long_stance.knee_force)
        assert all(f > 0 for f in short_stance.knee_force)
        assert all(f < 0 for f in swung.knee_force)


def test_hip_pd_reference_torso_or_vertical():
    """The hip PD servoes the joint angle (default) or the leg angle from the vertical (hip - pitch)."""
    stance = ControllerState(CPGState((1.0,) * 4, (-1.0,) * 4, (0.0,) * 4, (0.0,) * 4), (0.0,) * 4)
    z4 = (0.0,) * 4
    nose_down = Sensors(0.0, 0.2, 0.2, 0.0, 0.0, (-0.238,) * 4, z4, (0.19,) * 4, z4, (17.0,) * 4, (True,) * 4)
    torques = {}
    for ref in ("torso", "vertical"):
        p = control_params(config_from_dict({"pd": {"hip_reference": ref}}), 1.1)
        torques[ref] = control_step(stance, nose_down, p, 0.001)[1].hip_torque[0]
    # joint angle -0.238 vs target -0.438: pull back; leg from the vertical -0.438: on target
    assert torques["torso"] < -1.0
    assert abs(torques["vertical"]) < 1e-9


def test_speed_map_interpolates():
    from gaitsim.controller import speed_parameters
    pt = dict(s=1.0, tr=0.05, stance_hip_target=-0.4, stance_hip_kp=8, stance_length_kp=2000,
              swing_length_target=0.06, swing_length_kp=1800)
    cfg = config_from_dict({"speed": 1.5, "speed_map": [{"speed": 1.0, **pt}, {"speed": 2.0, **pt, "s": 2.0}]})
    assert speed_parameters(cfg, 1.5)["s"] == 1.5


def test_every_speed_parameter_reaches_the_controller():
    """With the shipped model, a key the speed_map does not give still acts; one it gives is refused."""
    from gaitsim.config import load_config
    from tests.conftest import ROOT
    model = ROOT / "configs" / "model.yaml"
    base = control_params(load_config(model, ["speed=1.0"]), 1.0)
    for key, field in [("cpg.tr=0.06", "tr"), ("pd.swing.length_kp=1500", "sw_len_kp"),
                       ("feedback.k2=0.01", "k2"), ("feedback.k1=2", "k1")]:
        p = control_params(load_config(model, ["speed=1.0", key]), 1.0)
        assert getattr(p, field) != getattr(base, field), key
    from gaitsim.config import ConfigError
    for key in ("pd.stance.hip_kp=99", "cpg.s=2.0", "pd.stance.length_kp=1800", "pd.swing.length_target=0.1",
                "pd.stance.hip_target=-0.6"):
        # the speed_map gives it, so the override would change nothing: refused, naming the per-point key
        with pytest.raises(ConfigError, match=r"would have no effect.*speed_map\.N\."):
            load_config(model, ["speed=1.0", key])
    # per point it acts
    p = control_params(load_config(model, ["speed=1.08", "speed_map.3.stance_hip_kp=99"]), 1.08)
    assert p.st_hip_kp == 99


def test_shipped_speed_path_changes_the_top_only():
    """Up to 1.85 m/s only the stance hip target and gain vary; above, s falls, the stance leg stiffens."""
    from gaitsim.config import load_config
    from tests.conftest import ROOT
    model = ROOT / "configs" / "model.yaml"
    slow, mid, top = (control_params(load_config(model, [f"speed={v}"]), v) for v in (0.23, 1.85, 2.7))
    assert (slow.s, slow.st_len_kp, slow.sw_len) == (mid.s, mid.st_len_kp, mid.sw_len)
    assert top.s < mid.s and top.st_len_kp > mid.st_len_kp and top.sw_len < mid.sw_len
    assert slow.tr == mid.tr == top.tr and slow.sw_len_kp == top.sw_len_kp


def test_speed_map_points_must_agree_on_parameters():
    import pytest
    from gaitsim.config import ConfigError
    with pytest.raises(ConfigError, match="same speed parameters"):
        config_from_dict({"speed": 1.0, "speed_map": [{"speed": 0.5, "s": 1.0}, {"speed": 1.5, "tr": 0.05}]})


def control_step_by_leg(state, sen, p, dt):
    """The control law as a plain loop over the legs: the readable reference for ``control_step``."""
    from gaitsim.controller import Command
    from gaitsim.cpg import cpg_step
    load = tuple(f + p.load_alpha * (x - f) for f, x in zip(state.load_filtered, sen.load))
    feed_e, feed_f = [], []
    for i in range(4):
        theta = sen.hip[i] - sen.pitch if p.hip_vertical else sen.hip[i]
        hip_fb = p.k1 * (theta - p.theta0)
        feed_e.append(hip_fb)
        feed_f.append(-hip_fb - p.k2 * load[i])
    cpg = cpg_step(state.cpg, p.weights, p.s, p.tr, feed_e, feed_f, dt)
    torques, forces, swing = [], [], []
    for i in range(4):
        sw = cpg.uf[i] > 0.0
        hip, hip_rate = sen.hip[i], sen.hip_rate[i]
        if p.pd_vertical:
            hip, hip_rate = hip - sen.pitch, hip_rate - sen.pitch_rate
        if sw:
            tq = p.sw_hip_kp * (p.sw_hip - hip) - p.sw_hip_kd * hip_rate
            fk = p.sw_len_kp * (p.sw_len - sen.length[i]) - p.sw_len_kd * sen.length_rate[i]
        else:
            tq = p.st_hip_kp * (p.st_hip - hip) - p.st_hip_kd * hip_rate
            fk = p.st_len_kp * (p.st_len - sen.length[i]) - p.st_len_kd * sen.length_rate[i]
            if p.st_push_only:
                fk = max(fk, 0.0)
        torques.append(tq)
        forces.append(fk)
        swing.append(sw)
    return ControllerState(cpg, load), Command(tuple(torques), tuple(forces), tuple(swing))


@pytest.mark.parametrize("options", [
    {}, {"feedback": {"hip_reference": "vertical", "load_filter_tau": 0.005},
         "pd": {"hip_reference": "vertical"}}, {"pd": {"stance_push_only": True}}])
def test_control_step_is_the_loop_over_the_legs_bit_for_bit(options):
    """Random sensor readings and states, both hip references, raw and filtered loads."""
    import numpy as np
    rng = np.random.default_rng(3)
    cfg = config_from_dict({**options, "feedback": {"k2": 0.07, **options.get("feedback", {})}})
    p = control_params(cfg, 1.3)

    def four(lo=-1.0, hi=1.0):
        return tuple(rng.uniform(lo, hi, 4).tolist())
    for _ in range(2000):
        st = ControllerState(CPGState(four(), four(), four(), four()), four(0, 30))
        load = four(0, 30)
        sen = Sensors(0.0, 0.2, rng.uniform(-0.3, 0.3), 1.0, rng.uniform(-2, 2), four(), four(-5, 5),
                      four(0.1, 0.2), four(), load, tuple(f > 0 for f in load))
        assert control_step(st, sen, p, 0.0005) == control_step_by_leg(st, sen, p, 0.0005)


def speed_parameters_by_dict(cfg, speed):
    """The speed path as it was first written, a dict per call: the readable reference for ``SpeedPath``."""
    from operator import attrgetter
    from gaitsim.config import SHADOWED_KEY
    out = {k: attrgetter(key)(cfg) for k, key in SHADOWED_KEY.items()}
    pts = cfg.speed_map
    if not pts:
        return out
    keys = pts[0].given()
    points = [(p.speed, {k: getattr(p, k) for k in keys}) for p in pts]
    if speed <= points[0][0]:
        out.update(points[0][1])
        return out
    for (v_lo, lo), (v_hi, hi) in zip(points, points[1:]):
        if speed <= v_hi:
            f = (speed - v_lo) / (v_hi - v_lo)
            out.update({k: (1 - f) * lo[k] + f * hi[k] for k in keys})
            return out
    out.update(points[-1][1])
    return out


def test_speed_path_gives_the_parameters_of_its_readable_form_bit_for_bit():
    """``SpeedPath(cfg)(v)`` (slots filled from precomputed points, as the episode loop asks) and
    ``SpeedPath.parameters`` against the dict-per-call form: below, on, between and beyond the shipped map's points."""
    import numpy as np
    from gaitsim.config import load_config
    from gaitsim.controller import SPEED_FIELDS, SpeedPath
    from tests.conftest import ROOT
    cfg = load_config(ROOT / "configs" / "model.yaml")
    path = SpeedPath(cfg)
    speeds = [p.speed for p in cfg.speed_map] + np.linspace(0.0, 3.5, 3001).tolist()
    for v in speeds:
        sp = speed_parameters_by_dict(cfg, v)
        assert path.parameters(v) == sp, v
        assert path(v) == path.base._replace(**{f: sp[k] for f, k in SPEED_FIELDS.items()}), v
    assert path(0.0).s != path(3.5).s   # the map does move the parameters
    bare = config_from_dict({})          # no speed_map: the cpg and pd values at every speed
    assert SpeedPath(bare)(1.0) == SpeedPath(bare)(2.0) == SpeedPath(bare).base
    assert SpeedPath(bare).parameters(1.0) == speed_parameters_by_dict(bare, 1.0)
