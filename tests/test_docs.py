"""Docs generated from code stay in step with it."""
from gaitsim.config import config_markdown
from tests.conftest import ROOT


def test_config_reference_is_current():
    assert (ROOT / "docs" / "config.md").read_text() == config_markdown(), \
        "docs/config.md is stale: python3 -c 'from gaitsim.config import config_markdown; " \
        "print(config_markdown(), end=\"\")' > docs/config.md"


def _pins():
    """constraints.txt as {normalised name: version}."""
    from packaging.utils import canonicalize_name
    pins = {}
    for line in (ROOT / "constraints.txt").read_text().splitlines():
        line = line.split("#")[0].strip()
        if line:
            name, sep, version = line.partition("==")
            assert sep, f"constraints.txt: {line!r} is not an exact pin (name==version)"
            pins[canonicalize_name(name)] = version
    return pins


def test_constraints_pin_every_declared_dependency():
    """The README installs with -c constraints.txt: each dependency pyproject.toml names (runtime
    and test) must be pinned there, to a version its lower bound allows."""
    import pytest
    tomllib = pytest.importorskip("tomllib")  # Python >= 3.11 (the pins are for 3.11)
    from packaging.requirements import Requirement
    from packaging.utils import canonicalize_name
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    declared = project["dependencies"] + project["optional-dependencies"]["test"]
    pins = _pins()
    for spec in declared:
        req = Requirement(spec)
        name = canonicalize_name(req.name)
        assert name in pins, f"constraints.txt does not pin {req.name} (pyproject.toml: {spec!r})"
        assert req.specifier.contains(pins[name]), \
            f"constraints.txt pins {req.name}=={pins[name]}, outside pyproject.toml's {spec!r}"


def test_readme_commands_use_the_constraints():
    readme = (ROOT / "README.md").read_text()
    ci = (ROOT / ".ci" / "run").read_text()
    assert "pip install -c constraints.txt . && gaitsim sweep configs/paper.yaml" in readme
    assert 'pip install -c constraints.txt ".[test]" && python3 -m pytest -q' in readme
    assert "-c constraints.txt" in ci


def test_markdown_tables_end_where_their_rows_end():
    """A table inside a list item needs a blank line after it, or the prose below renders as table rows
    (seven did in docs/reproduction.md until session 24). markdown-it-py comes with rich."""
    from markdown_it import MarkdownIt
    md = MarkdownIt("commonmark").enable("table")
    files = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md")), *sorted(ROOT.glob("*/README.md")),
             *sorted((ROOT / "urdf").glob("*/README.md"))]
    bad = []
    for f in files:
        text = f.read_text()
        lines = text.splitlines()
        for tok in md.parse(text):
            if tok.type == "table_open":
                a, b = tok.map
                bad += [f"{f.relative_to(ROOT)}:{i + 1}: {lines[i][:60]!r}" for i in range(a, b)
                        if not lines[i].strip().startswith("|")]
    assert not bad, "prose inside a table (add a blank line after the table):\n" + "\n".join(bad[:10])
