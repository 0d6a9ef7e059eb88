"""Bad input (issue 5): every bad config, --set or URDF gives a short message naming the file,
the key (and line) and what was expected, exits with code 2 and writes no file."""
from __future__ import annotations

import xml.etree.ElementTree as ET

import pytest
from typer.testing import CliRunner

from gaitsim.config import ConfigError, config_from_dict, load_config, suggest
from gaitsim.model import bundled_urdf
from gaitsim_cli.main import app

MINI = "name: mini\nduration: 0.5\n"
SPEED_MAP = """speed_map:
  - {speed: 0.5, s: 1.5, tr: 0.05, stance_hip_target: -0.4, stance_hip_kp: 8, stance_length_kp: 1900,
     swing_length_target: 0.12, swing_length_kp: 1800}
  - {speed: 1.5, s: 2.0, tr: 0.04, stance_hip_target: -0.4, stance_hip_kp: 8, stance_length_kp: 1900,
     swing_length_target: 0.12, swing_length_kp: 1800}
"""


def invoke(args, cwd):
    """`gaitsim ARGS` in-process: (exit code, stderr lines, files left in cwd)."""
    runner = CliRunner()
    result = runner.invoke(app, [str(a) for a in args], catch_exceptions=False)
    lines = [ln for ln in result.stderr.splitlines() if not ln.startswith("running ")]
    return result.exit_code, lines, sorted(p.name for p in cwd.iterdir())


# (id, config file text or None for no file, extra args, [expected fragments of the message])
CONFIG_CASES = [
    ("missing-file", None, [], ["c.yaml: config file does not exist"]),
    ("not-yaml", "a: [1, 2\n", [], ["c.yaml:", "not valid YAML"]),
    ("binary", b"\x00\xff\xfe\x00", [], ["c.yaml: not a text file, expected YAML"]),
    ("empty", "", [], ["c.yaml: the config file is empty, expected a mapping of keys"]),
    ("only-comments", "# nothing here\n", [], ["c.yaml: the config file is empty"]),
    ("list", "- name: a\n- name: b\n", [], ["c.yaml: expected a mapping of keys at the top level, got a list"]),
    ("scalar", "just text\n", [], ["c.yaml: expected a mapping of keys at the top level, got a str"]),
    ("duplicate-key", MINI + "duration: 2\n", [], ["c.yaml:2: key 'duration' is given twice (lines 2 and 3)"]),
    ("unknown-section", MINI + "feedbak:\n  k2: 0.1\n", [],
     ["c.yaml:3: unknown key 'feedbak' (did you mean 'feedback'?)"]),
    ("unknown-nested", MINI + "feedback:\n  kk2: 0.1\n", [],
     ["c.yaml:4: unknown key 'feedback.kk2' (did you mean 'feedback.k2'?)"]),
    ("unknown-leaf-at-top", MINI + "k2: 0.1\n", [], ["c.yaml:3: unknown key 'k2' (did you mean 'feedback.k2'?)"]),
    ("speed-word", MINI + "speed: fast\n", [],
     ["c.yaml:3: key 'speed': expected a number (m/s) or a mapping {start, end, accel}, got 'fast'"]),
    ("speed-negative", MINI + "speed: -1\n", [], ["c.yaml:3: key 'speed': expected a speed > 0 m/s, got -1"]),
    ("ramp-missing-accel", MINI + "speed: {start: 1.0, end: 2.0}\n", [],
     ["c.yaml:3: key 'speed': missing required key accel"]),
    ("ramp-bad-end", MINI + "speed: {start: 1.0, end: -2.0, accel: 0.1}\n", [],
     ["c.yaml:3: key 'speed.end': expected a value > 0, got -2.0"]),
    ("timestep-zero", MINI + "physics:\n  timestep: 0\n", [],
     ["c.yaml:4: key 'physics.timestep': expected a value > 0 (physics step, s), got 0"]),
    ("timestep-negative", MINI + "physics:\n  timestep: -0.001\n", [],
     ["c.yaml:4: key 'physics.timestep': expected a value > 0"]),
    ("timestep-above-10ms", MINI + "physics:\n  timestep: 0.02\n", [],
     ["c.yaml:4: key 'physics.timestep': expected a value <= 0.01 (physics step, s), got 0.02"]),
    ("duration-zero", "duration: 0\n", [], ["c.yaml:1: key 'duration': expected a value > 0", "got 0"]),
    ("duration-negative", "duration: -3\n", [], ["c.yaml:1: key 'duration': expected a value > 0", "got -3"]),
    ("duration-nan", "duration: .nan\n", [], ["c.yaml:1: key 'duration': expected a finite number"]),
    ("gain-negative", MINI + "feedback:\n  k2: -0.1\n", [],
     ["c.yaml:4: key 'feedback.k2': expected a value >= 0 (leg-loading feedback gain, 1/N), got -0.1"]),
    ("stiffness-negative", MINI + "pd:\n  stance:\n    hip_kp: -8\n", [],
     ["c.yaml:5: key 'pd.stance.hip_kp': expected a value >= 0"]),
    ("time-constant-zero", MINI + "cpg:\n  tr: 0\n", [], ["c.yaml:4: key 'cpg.tr': expected a value > 0"]),
    ("gravity-negative", MINI + "physics:\n  gravity: -9.81\n", [],
     ["c.yaml:4: key 'physics.gravity': expected a value > 0, got -9.81"]),
    ("seed-fraction", MINI + "seed: 1.5\n", [], ["c.yaml:3: key 'seed': expected a whole number", "got 1.5"]),
    ("choice", MINI + "feedback:\n  hip_reference: up\n", [],
     ["c.yaml:4: key 'feedback.hip_reference': expected one of 'torso' or 'vertical'", "got 'up'"]),
    ("section-not-mapping", MINI + "cpg: 3\n", [], ["c.yaml:3: key 'cpg': expected a mapping of keys, got 3"]),
    ("speed-outside-map", MINI + "speed: 5\n" + SPEED_MAP, [],
     ["c.yaml:3: key 'speed': expected a speed within the speed_map range 0.5..1.5 m/s, got 5 m/s"]),
    ("ramp-outside-map", MINI + "speed: {start: 0.6, end: 2.0, accel: 0.1}\n" + SPEED_MAP, [],
     ["c.yaml:3: key 'speed': expected a speed within the speed_map range 0.5..1.5 m/s, got 0.6..2 m/s"]),
    ("speed-map-typo", MINI + "speed_map:\n  - {speed: 1, sped: 2}\n", [],
     ["c.yaml:4: unknown key 'speed_map.0.sped' (did you mean 'speed_map.0.speed'?)"]),
    ("urdf-key-missing-file", MINI + "model:\n  urdf: nothere.urdf\n", [],
     ["c.yaml:4: key 'model.urdf':", "nothere.urdf does not exist"]),
    ("base-missing", "base: nothere.yaml\n", [], ["c.yaml:1: key 'base':", "nothere.yaml does not exist"]),
    # --set
    ("set-no-equals", MINI, ["--set", "duration"],
     ["--set 'duration': expected KEY=VALUE, e.g. --set feedback.k2=0.08"]),
    ("set-empty-key", MINI, ["--set", "=1"], ["--set '=1': the key before '=' is empty"]),
    ("set-unknown-section", MINI, ["--set", "feedbak.k2=0.1"],
     ["--set 'feedbak.k2=0.1': unknown key 'feedbak.k2' (did you mean 'feedback.k2'?)"]),
    ("set-unknown-nested", MINI, ["--set", "feedback.k3=1"],
     ["--set 'feedback.k3=1': unknown key 'feedback.k3' (did you mean 'feedback.k2'?)"]),
    ("set-unparsable", MINI, ["--set", "feedback.k2=[1"],
     ["--set 'feedback.k2=[1': cannot parse the value '[1'"]),
    ("set-wrong-type", MINI, ["--set", "feedback.k2=abc"],
     ["--set 'feedback.k2=abc': key 'feedback.k2': expected a number (leg-loading feedback gain, 1/N), got 'abc'"]),
    ("set-speed-word", MINI, ["--set", "speed=fast"],
     ["--set 'speed=fast': key 'speed': expected a number (m/s) or a mapping {start, end, accel}, got 'fast'"]),
    ("set-out-of-range", MINI, ["--set", "physics.timestep=0.5"],
     ["--set 'physics.timestep=0.5': key 'physics.timestep': expected a value <= 0.01"]),
    ("set-not-a-section", MINI, ["--set", "duration.x=1"],
     ["--set 'duration.x=1': key 'duration' is not a section, cannot set 'duration.x'"]),
    ("set-speed-map-index", MINI + SPEED_MAP, ["--set", "speed_map.2.s=1.6"],
     ["--set 'speed_map.2.s=1.6': key 'speed_map' is a list of 2 items, so '2' in 'speed_map.2.s' "
      "must be an index 0-1"]),
    ("set-speed-map-value", MINI + SPEED_MAP, ["--set", "speed_map.1.stance_length_kp=-1"],
     ["--set 'speed_map.1.stance_length_kp=-1': key 'speed_map.1.stance_length_kp': expected a value >= 0"]),
    ("set-urdf-missing", MINI, ["--set", "model.urdf=/nonexistent/q.urdf"],
     ["--set 'model.urdf=/nonexistent/q.urdf': key 'model.urdf': /nonexistent/q.urdf does not exist"]),
    ("geometry-typo", MINI, ["--set", "model.geometry.hipx=0.15"],
     ["--set 'model.geometry.hipx=0.15': unknown key 'model.geometry.hipx' (did you mean 'model.geometry.hip_x'?)"]),
    ("geometry-negative", MINI + "model:\n  geometry: {torso_length: -0.5}\n", [],
     ["c.yaml:4: key 'model.geometry.torso_length': expected a value > 0"]),
    ("geometry-and-urdf", MINI + "model:\n  urdf: q.urdf\n", ["--set", "model.geometry.hip_x=0.15"],
     ["key 'model.geometry': give either model.urdf or model.geometry, not both"]),
    ("push-window-empty", MINI + "perturbation: {push: 1.0, push_from: 5, push_until: 2}\n", [],
     ["key 'perturbation.push_until': expected a time after perturbation.push_from (5 s), got 2 s"]),
]


@pytest.mark.parametrize("case", CONFIG_CASES, ids=[c[0] for c in CONFIG_CASES])
def test_bad_config_exits_2_with_one_clear_message(case, tmp_path, monkeypatch):
    _, text, extra, fragments = case
    monkeypatch.chdir(tmp_path)
    cfg = tmp_path / "c.yaml"
    if isinstance(text, bytes):
        cfg.write_bytes(text)
    elif text is not None:
        cfg.write_text(text)
    code, lines, left = invoke(["run", "c.yaml", "--out", "o.h5", *extra], tmp_path)
    assert code == 2, lines
    assert 1 <= len(lines) <= 2, lines
    assert all(ln.startswith("error: ") for ln in lines), lines
    message = "\n".join(lines)
    for fragment in fragments:
        assert fragment in message, message
    assert left == (["c.yaml"] if text is not None else []), "no output (or temporary) file is left"


def test_folder_as_config(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "d").mkdir()
    code, lines, _ = invoke(["run", "d", "--out", "o.h5"], tmp_path)
    assert code == 2 and len(lines) == 1
    assert lines[0].startswith("error: ") and lines[0].endswith("d: is a directory, expected a YAML config file")


def test_error_in_a_base_file_is_reported_there(tmp_path):
    (tmp_path / "base.yaml").write_text("name: b\nfeedback:\n  k2: -1\n")
    (tmp_path / "child.yaml").write_text("base: base.yaml\nduration: 1\n")
    with pytest.raises(ConfigError) as err:
        load_config(tmp_path / "child.yaml")
    assert str(err.value) == (f"{tmp_path / 'base.yaml'}:3: key 'feedback.k2': expected a value >= 0 "
                              "(leg-loading feedback gain, 1/N), got -1")


def test_overrides_do_not_change_the_callers_mapping():
    data = {"feedback": {"k2": 0.1}, "speed": {"start": 1.0, "end": 1.2, "accel": 0.1}}
    config_from_dict(data, overrides=["feedback.k2=0.2", "speed.end=1.1"])
    assert data == {"feedback": {"k2": 0.1}, "speed": {"start": 1.0, "end": 1.2, "accel": 0.1}}


def test_set_reaches_one_speed_map_point():
    data = {"speed_map": [{"speed": 0.5, "s": 1.5}, {"speed": 1.5, "s": 2.0}]}
    cfg = config_from_dict(data, overrides=["speed_map.0.s=1.2"])
    assert [p.s for p in cfg.speed_map] == [1.2, 2.0]
    assert data["speed_map"][0]["s"] == 1.5, "the caller's mapping is left alone"


def test_an_override_the_speed_map_shadows_exits_2_and_writes_nothing(tmp_path, monkeypatch):
    """`--set cpg.s=2.0` on a model whose speed map gives s would run unchanged: refused, with the
    per-point key to use; in a sweep grid the same, naming the file and line."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "m.yaml").write_text("duration: 1\nspeed: 1.0\nspeed_map:\n  - {speed: 0.5, s: 1.5}\n"
                                     "  - {speed: 1.5, s: 2.0}\n")
    code, lines, files = invoke(["run", "m.yaml", "--set", "cpg.s=1.8", "--out", "o.h5"], tmp_path)
    assert code == 2 and len(lines) == 1 and "o.h5" not in files
    assert "'cpg.s' would have no effect" in lines[0] and "speed_map.N.s=VALUE, N = 0..1" in lines[0]
    (tmp_path / "sw.yaml").write_text("base: m.yaml\nsweep:\n  - grid:\n      cpg.s: [1.5, 2.0]\n")
    code, lines, files = invoke(["sweep", "sw.yaml", "--out", "out"], tmp_path)
    assert code == 2 and "sw.yaml:4: key 'cpg.s' would have no effect" in " ".join(lines)
    assert not (tmp_path / "out").exists() or not any((tmp_path / "out").glob("*.h5"))
    # without a speed map the same key acts
    assert config_from_dict({}, overrides=["cpg.s=1.8"]).cpg.s == 1.8


@pytest.mark.parametrize("key, expected", [
    ("feedbak.k2", "feedback.k2"), ("feedback.kk2", "feedback.k2"), ("physics.timestpe", "physics.timestep"),
    ("pd.stnce.hip_kp", "pd.stance.hip_kp"), ("feedbak", "feedback"), ("k2", "feedback.k2"),
    ("speed.accell", "speed.accel"), ("speed_map.2.stance_hip_kpp", "speed_map.2.stance_hip_kp"),
])
def test_suggestions_name_the_full_dotted_key(key, expected):
    assert suggest(key) == f" (did you mean '{expected}'?)"


def test_no_suggestion_when_nothing_is_close():
    assert suggest("zzzzzz") == ""


# -- URDF --------------------------------------------------------------------------------------

def _edited_urdf(edit) -> str:
    tree = ET.parse(bundled_urdf())
    edit(tree.getroot())
    return ET.tostring(tree.getroot(), encoding="unicode")


def _link(root, name):
    return next(link for link in root.iter("link") if link.get("name") == name)


def _joint(root, name):
    return next(j for j in root.iter("joint") if j.get("name") == name)


def _heavier(root):
    m = _link(root, "torso").find("inertial/mass")
    m.set("value", str(float(m.get("value")) + 1.0))


def _negative_mass(root):
    _link(root, "torso").find("inertial/mass").set("value", "-4")


def _rename_knee(root):
    _joint(root, "LH_knee").set("name", "LH_knee_renamed")


def _knee_revolute(root):
    _joint(root, "LH_knee").set("type", "revolute")


URDF_CASES = [
    ("garbage", lambda: "this is not <xml", [":1: not valid XML (XML_ERROR_PARSING"]),
    ("truncated", lambda: bundled_urdf().read_text()[: len(bundled_urdf().read_text()) // 2],
     ["not valid XML (XML_ERROR_PARSING"]),
    ("not-a-robot", lambda: "<foo/>", ["not a usable URDF (expected a robot element)"]),
    ("no-links", lambda: '<robot name="x"/>', ["not a usable URDF (No links found in URDF file)"]),
    ("empty", lambda: "", ["is empty, expected a URDF file"]),
    ("total-mass", lambda: _edited_urdf(_heavier), ["total mass 8.0000 kg, expected 7.0 kg (paper)"]),
    ("negative-mass", lambda: _edited_urdf(_negative_mass), ["link 'torso' has mass -4 kg, expected > 0"]),
    ("missing-joint", lambda: _edited_urdf(_rename_knee), ["joints ['LH_knee'] missing; the controller needs"]),
    ("wrong-joint-type", lambda: _edited_urdf(_knee_revolute), ["wrong joint types (LH_knee is revolute)"]),
]


def test_geometry_off_the_papers_mass_exits_2_naming_the_key(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "c.yaml").write_text(MINI + "model:\n  geometry: {torso_mass: 5.0}\n")
    code, lines, left = invoke(["run", "c.yaml", "--out", "o.h5"], tmp_path)
    assert code == 2 and len(lines) == 1, lines
    assert lines[0].startswith("error: model.geometry: ") and "total mass 8.0000 kg, expected 7.0 kg" in lines[0]
    assert left == ["c.yaml"]


@pytest.mark.parametrize("case", URDF_CASES, ids=[c[0] for c in URDF_CASES])
def test_bad_urdf_exits_2_naming_the_file(case, tmp_path, monkeypatch, capfd):
    _, text, fragments = case
    monkeypatch.chdir(tmp_path)
    (tmp_path / "q.urdf").write_text(text())
    (tmp_path / "c.yaml").write_text(MINI + "model:\n  urdf: q.urdf\n")
    code, lines, left = invoke(["run", "c.yaml", "--out", "o.h5"], tmp_path)
    assert code == 2, lines
    assert len(lines) == 1 and lines[0].startswith(f"error: model.urdf: {tmp_path / 'q.urdf'}"), lines
    for fragment in fragments:
        assert fragment in lines[0], lines
    assert left == ["c.yaml", "q.urdf"]
    captured = capfd.readouterr()  # Bullet's own parser chatter is captured, not printed
    assert "b3Error" not in captured.out + captured.err


def test_urdf_folder(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "q.urdf").mkdir()
    (tmp_path / "c.yaml").write_text(MINI + "model:\n  urdf: q.urdf\n")
    code, lines, _ = invoke(["run", "c.yaml", "--out", "o.h5"], tmp_path)
    assert code == 2
    assert lines == [f"error: c.yaml:4: key 'model.urdf': {tmp_path / 'q.urdf'} is a folder, expected a URDF file"]


def test_a_sweep_config_given_to_run_says_to_use_sweep(tmp_path, root):
    code, lines, files = invoke(["run", root / "configs" / "sweep_example.yaml", "--out", tmp_path / "o.h5"], tmp_path)
    assert code == 2 and len(lines) == 1 and files == []
    assert "unknown key 'sweep': this is a sweep config (run it with `gaitsim sweep`)" in lines[0]


@pytest.mark.parametrize("args, message", [
    (["--workers", "0"], "error: --workers 0: expected a whole number >= 1"),
    (["--executor", "foo"], "error: --executor 'foo': expected one of"),
])
def test_a_dry_run_checks_the_executor_options_as_a_run_would(tmp_path, root, args, message):
    code, lines, files = invoke(["sweep", root / "configs" / "sweep_example.yaml", "--dry-run",
                                 "--out", tmp_path / "out", *args], tmp_path)
    assert code == 2 and lines and lines[0].startswith(message), lines
    assert files == []
