"""symmetric3rpr.widgets (the package): its public names, and the players of the four explorers.

Each explorer module has its own tests (tests/test_widgets_<module>.py).
"""

import ipywidgets
import pytest
from IPython.display import HTML

from symmetric3rpr import widgets as w

EXPLORERS = ["deltoid_explorer", "slice_explorer", "assembly_mode_explorer", "path_explorer"]
PLAYERS = ["deltoid_player", "slice_player", "assembly_mode_player", "path_player"]
CLASSES = ["DeltoidExplorer", "SliceExplorer", "AssemblyModeExplorer", "PathExplorer"]


def test_public_names():
    assert set(w.__all__) == {"running_under_test", *EXPLORERS, *PLAYERS, *CLASSES}
    for name in w.__all__:
        assert getattr(w, name).__doc__, name


@pytest.mark.parametrize("explorer, cls", list(zip(EXPLORERS, CLASSES, strict=True)))
def test_explorers_are_widgets(explorer, cls):
    box = getattr(w, explorer)()
    assert isinstance(box, ipywidgets.VBox) and isinstance(box.explorer, getattr(w, cls))
    assert box.explorer.image in box.children and box.explorer.status in box.children
    assert box.explorer.error is None and box.explorer.message is None


@pytest.mark.parametrize("player", PLAYERS)
def test_players_are_offline_and_scrub(player):
    out = getattr(w, player)(frames=3)
    assert isinstance(out, HTML)
    html = out.data
    assert "http://" not in html and "https://" not in html
    assert html.count("data:image/png;base64") == 3
    assert 'type="range"' in html  # the scrubbing slider


@pytest.mark.parametrize("player", PLAYERS)
@pytest.mark.parametrize(
    "frames, error",
    [(1, ValueError), (501, ValueError), (True, TypeError), (3.0, TypeError), ("3", TypeError)],
)
def test_players_refuse_bad_frames(player, frames, error):
    with pytest.raises(error, match="frames must be an integer"):
        getattr(w, player)(frames=frames)


def test_players_keep_short_under_test(monkeypatch):
    monkeypatch.setenv("SYMMETRIC3RPR_UNDER_TEST", "1")
    assert w.deltoid_player().data.count("data:image/png;base64") == 6
    monkeypatch.setenv("SYMMETRIC3RPR_UNDER_TEST", "0")
    assert w.running_under_test() is False
