"""Tables, the manifest and figures are written atomically: the old file or the whole new one, never half."""
import os

import pytest

from gaitsim.atomic import replacing, write_text_atomic


def test_text_is_written_whole_with_plain_permissions(tmp_path):
    path = tmp_path / "table.md"
    write_text_atomic(path, "| a |\n")
    write_text_atomic(path, "| b |\n")
    assert path.read_text() == "| b |\n"
    mask = os.umask(0)
    os.umask(mask)
    assert path.stat().st_mode & 0o777 == 0o666 & ~mask
    assert [p.name for p in tmp_path.iterdir()] == ["table.md"]


def test_a_write_that_fails_leaves_the_old_file_and_no_temporary(tmp_path):
    path = tmp_path / "summary.csv"
    path.write_text("old\n")
    with pytest.raises(RuntimeError):
        with replacing(path) as tmp:
            tmp.write_text("half")
            raise RuntimeError("disk full")
    assert path.read_text() == "old\n"
    assert [p.name for p in tmp_path.iterdir()] == ["summary.csv"]


def test_a_figure_that_fails_to_save_leaves_nothing(tmp_path, monkeypatch):
    import matplotlib.pyplot as plt
    from gaitsim import figures
    fig, ax = plt.subplots()
    ax.plot([0, 1], [0, 1])
    paths = figures.save(fig, tmp_path / "fig_a")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fig_a.png", "fig_a.svg"] == sorted(p.name for p in paths)

    def broken(self, *args, **kwargs):
        raise OSError("disk full")
    monkeypatch.setattr(type(fig), "savefig", broken)
    fig, ax = plt.subplots()
    with pytest.raises(OSError):
        figures.save(fig, tmp_path / "fig_b")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fig_a.png", "fig_a.svg"]
