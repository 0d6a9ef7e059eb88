"""Docs generated from code stay in step with it."""
from gaitsim.config import config_markdown
from tests.conftest import ROOT


def test_config_reference_is_current():
    assert (ROOT / "docs" / "config.md").read_text() == config_markdown(), \
        "docs/config.md is stale: python3 -c 'from gaitsim.config import config_markdown; " \
        "print(config_markdown(), end=\"\")' > docs/config.md"
