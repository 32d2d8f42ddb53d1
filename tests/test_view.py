"""`goalmine view`: the replay page in a real headless Chromium, checked against
the log's own frames (read independently by goalmine.logs), and its refusal of
broken logs."""

from __future__ import annotations

import io
import os
import re
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from typer.testing import CliRunner

from goalmine import logs, play
from goalmine.cli import app
from goalmine.view import build_replay

from _browser import Browser, chromium_path

# ../shared/data/real-logs beside the checkout, as tests/test_logs.py; GOALMINE_REAL_LOGS overrides it.
REAL = Path(os.environ.get("GOALMINE_REAL_LOGS", Path(__file__).resolve().parents[1].parent / "shared" / "data"
                           / "real-logs")) / "rcssserver-19"
LOG = REAL / "20261213191635-HELIOS_A_3-vs-HELIOS_B_3.rcg.gz"
MODEL = Path(__file__).resolve().parents[1] / "crates" / "model" / "tests" / "fixtures" / "mlp.model.json"
needs_real = pytest.mark.skipif(not LOG.is_file(), reason=f"real log not found at {LOG}")

CHROMIUM = chromium_path()
needs_browser = pytest.mark.skipif(CHROMIUM is None, reason="chromium not installed (apt-get install chromium)")
HEX = re.compile(r"^#[0-9a-f]{6}$")


@pytest.fixture(scope="module")
def page(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("view") / "replay.html"
    result = CliRunner().invoke(app, ["view", str(LOG), "-o", str(out), "--model", str(MODEL)])
    assert result.exit_code == 0, result.output
    return out


@pytest.fixture(scope="module")
def log() -> logs.GameLog:
    return logs.read(LOG)


@pytest.fixture()
def browser() -> Iterator[Browser]:
    assert CHROMIUM is not None
    b = Browser(CHROMIUM)
    try:
        yield b
    finally:
        b.close()


def _frame_row(log: logs.GameLog, cycle: int, stoppage: int) -> Any:
    f = log.frames
    rows = f[(f["time"] == cycle) & (f["stoppage"] == stoppage)]
    assert len(rows) == 1
    return rows.iloc[0]


@needs_real
def test_full_match_page_is_small_and_self_contained(page: Path) -> None:
    html = page.read_text()
    assert page.stat().st_size <= 5_000_000
    # no network: nothing is fetched from anywhere
    assert not re.search(r"""(src|href)\s*=\s*["']?(https?:)?//""", html)
    assert "<script src" not in html and "<link" not in html


@needs_real
@needs_browser
def test_selected_shot_shows_the_logs_own_frame_and_the_policy_targets(page: Path, log: logs.GameLog,
                                                                        browser: Browser) -> None:
    replay = build_replay(LOG, model=MODEL)
    shots = replay.data["shots"]
    assert len(shots) >= 5
    k = next(i for i, s in enumerate(shots) if s["class"] == "goal")
    browser.open(f"{page.as_uri()}#shot={k + 1}")
    st = browser.state()
    shot = shots[k]
    assert st["selected_shot"] == k and st["cycle"] == shot["cycle"] and st["stoppage"] == shot["stoppage"]
    row = _frame_row(log, shot["cycle"], shot["stoppage"])
    # positions are stored in centimetres: at most half of one off
    assert abs(st["ball"]["x"] - row["ball_x"]) <= 0.005 + 1e-9
    assert abs(st["ball"]["y"] - row["ball_y"]) <= 0.005 + 1e-9
    for p in st["players"]:
        prefix = f"{p['side']}{p['unum']}"
        assert abs(p["x"] - row[f"{prefix}_x"]) <= 0.005 + 1e-9, prefix
        assert abs(p["y"] - row[f"{prefix}_y"]) <= 0.005 + 1e-9, prefix
        assert p["stamina"] == round(row[f"{prefix}_stamina"]), prefix
        assert p["goalie"] == bool(int(row[f"{prefix}_state"]) & 0x8), prefix
    assert sum(p["goalie"] for p in st["players"]) == 2
    # hovering over the shooter shows its stamina from the log
    shooter = next(p for p in st["players"] if p["side"] == shot["side"] and p["unum"] == shot["unum"])
    at = browser.evaluate(f"window.goalmineView.toScreen({shooter['x']}, {shooter['y']})")
    browser.hover(at["x"], at["y"])
    tip = browser.evaluate("document.getElementById('tip').textContent")
    stamina = round(row[f"{shooter['side']}{shooter['unum']}_stamina"])
    assert f"stamina {stamina}" in tip, tip
    # the 15 targets across the attacked goal mouth, inset by the ball's radius from the posts
    targets = st["targets"]
    assert len(targets) == 15
    goal_x = (1 if shot["side"] == "l" else -1) * browser.evaluate("window.goalmineView.data.pitch.half_length")
    inset = log.params["goal_width"] / 2 - log.params["ball_size"]
    ys = sorted(t["y"] for t in targets)
    assert all(t["x"] == goal_x for t in targets)
    assert abs(ys[0] + inset) < 1e-3 and abs(ys[-1] - inset) < 1e-3
    for t in targets:
        assert HEX.match(t["p_colour"]) and HEX.match(t["score_colour"])
        assert (t["p"] is None) == (t["p_colour"] == "#8a8a8a")
    # P(inside posts) colours: green for the surest target, redder for the least sure
    surest = max((t for t in targets if t["p"] is not None), key=lambda t: t["p"])
    least = min((t for t in targets if t["p"] is not None), key=lambda t: t["p"])
    green = lambda c: int(c[3:5], 16) - int(c[1:3], 16)  # noqa: E731
    assert green(surest["p_colour"]) > green(least["p_colour"])
    # the decision shown is the one the page data holds, among kept targets
    chosen = [t for t in targets if t["chosen"]]
    assert len(chosen) == (0 if shot["view"]["chosen"] is None else 1)
    assert all(t["kept"] and t["score"] > shot["view"]["score_min"] for t in chosen)


@needs_real
@needs_browser
def test_keyboard_and_slider_move_the_replay(page: Path, browser: Browser) -> None:
    browser.open(f"{page.as_uri()}#cycle=1000")
    st = browser.state()
    start = st["frame"]
    assert st["cycle"] == 1000
    browser.key("ArrowRight", "ArrowRight", 39)
    assert browser.state()["frame"] == start + 1
    browser.key("ArrowRight", "ArrowRight", 39, shift=True)
    assert browser.state()["frame"] == start + 51
    browser.key("ArrowLeft", "ArrowLeft", 37)
    assert browser.state()["frame"] == start + 50
    browser.key("ArrowUp", "ArrowUp", 38)
    assert browser.state()["speed"] == 2
    browser.key("n", "KeyN", 78)
    st = browser.state()
    assert st["selected_shot"] is not None and st["shot"]["frame"] == st["frame"] > start + 50
    browser.key("p", "KeyP", 80)
    assert browser.state()["frame"] < st["frame"]
    browser.key(" ", "Space", 32)
    assert browser.state()["playing"] is True
    browser.key(" ", "Space", 32)
    assert browser.state()["playing"] is False
    # the play button by mouse, then space: one toggle each
    rect = browser.box("play")
    browser.click(rect[0] + rect[2] / 2, rect[1] + rect[3] / 2)
    assert browser.state()["playing"] is True
    browser.key(" ", "Space", 32)
    assert browser.state()["playing"] is False
    # a click at three quarters of the slider's track jumps there
    rect = browser.box("slider")
    browser.click(rect[0] + 0.75 * rect[2], rect[1] + rect[3] / 2)
    st = browser.state()
    assert abs(st["frame"] / (st["frames"] - 1) - 0.75) < 0.02


@needs_real
@needs_browser
def test_screenshot_shows_the_pitch_and_the_targets_colours(page: Path, browser: Browser) -> None:
    from PIL import Image

    browser.open(f"{page.as_uri()}#shot=1&zoom=1")
    shot = np.asarray(Image.open(io.BytesIO(browser.screenshot())).convert("RGB"))
    img = shot.reshape(-1, 3)
    assert img.std() > 10, "blank screenshot"
    colours, counts = np.unique(img, axis=0, return_counts=True)
    st = browser.state()
    hex_of = lambda c: "#" + "".join(f"{int(v):02x}" for v in c)  # noqa: E731
    assert hex_of(colours[counts.argmax()]) == st["pitch_colour"]
    assert counts.max() / len(img) > 0.3
    # each target's two discs are drawn in its colours where the page says they are (those not under a
    # player or the ball, which are drawn on top)
    def covered(x: float, y: float) -> bool:
        things = [(p["x"], p["y"]) for p in st["players"] if p["enabled"]] + [(st["ball"]["x"], st["ball"]["y"])]
        return any(np.hypot(x - px, y - py) < 2.0 for px, py in things)

    checked = 0
    for t in st["targets"]:
        for x, colour in ((t["x"], t["p_colour"]), (t["score_x"], t["score_colour"])):
            if covered(x, t["y"]):
                continue
            at = browser.evaluate(f"window.goalmineView.toScreen({x}, {t['y']})")
            pixel = shot[int(round(at["y"])), int(round(at["x"]))]
            assert np.abs(pixel.astype(int) - [int(colour[i:i + 2], 16) for i in (1, 3, 5)]).max() <= 2, (t, colour)
            checked += 1
    assert checked >= 20


def test_engine_log_replays(tmp_path: Path) -> None:
    play.play_match("mid", "mid_reach", seed=3, log_dir=tmp_path, cycles=600)
    (rcg,) = tmp_path.glob("*.rcg")
    out = tmp_path / "engine.html"
    cli = CliRunner().invoke(app, ["view", str(rcg), "-o", str(out)])
    assert cli.exit_code == 0, cli.output
    replay = build_replay(rcg)
    frames = logs.read(rcg).frames
    assert replay.frames == len(frames) >= 599
    assert out.stat().st_size < 1_000_000


def _log_info_error(path: Path) -> str:
    info = CliRunner().invoke(app, ["log", "info", str(path)])
    return info.output


@needs_real
def test_malformed_log_gives_the_log_info_error_and_no_page(tmp_path: Path) -> None:
    import gzip

    lines = gzip.decompress(LOG.read_bytes()).decode().splitlines(keepends=True)
    bad = tmp_path / "bad.rcg"
    bad.write_text("".join(lines[:20]) + "(show 1 garbage\n" + "".join(lines[20:40]))
    out = tmp_path / "bad.html"
    result = CliRunner().invoke(app, ["view", str(bad), "-o", str(out)])
    assert result.exit_code == 2
    info = _log_info_error(bad)
    assert "expected `((b)`" in info
    # the same message: `log info` prefixes the path
    assert info.split(": ", 1)[1].strip().replace("\n", "") in result.output.replace("\n", "")
    assert not out.exists()


@needs_real
def test_truncated_log_is_refused_unless_lenient(tmp_path: Path) -> None:
    cut = tmp_path / "cut.rcg.gz"
    cut.write_bytes(LOG.read_bytes()[:300_000])
    out = tmp_path / "cut.html"
    result = CliRunner().invoke(app, ["view", str(cut), "-o", str(out)])
    assert result.exit_code == 2
    assert "(truncated)" in result.output and "compressed stream ends early" in result.output
    assert "compressed stream ends early" in _log_info_error(cut)
    assert not out.exists()
    result = CliRunner().invoke(app, ["view", str(cut), "-o", str(out), "--lenient"])
    assert result.exit_code == 0, result.output
    assert out.exists() and "warning" in result.output


@needs_real
def test_shots_file_gives_the_rows_of_this_match_and_the_rust_scores(tmp_path: Path) -> None:
    from goalmine import data
    from goalmine.models import load_model, score_model

    other = REAL / "20261213192515-HELIOS_A_4-vs-HELIOS_B_3.rcg.gz"
    ex = data.extract([LOG, other])
    shots_path, _ = data.write_shots(ex.shots, tmp_path / "shots.parquet", ex.blocked)
    mined = build_replay(LOG)
    given = build_replay(LOG, shots=shots_path, model=MODEL)
    mine = ex.shots[ex.shots["match_id"] == LOG.name.removesuffix(".rcg.gz")]
    assert [s["cycle"] for s in given.data["shots"]] == list(mine["cycle"]) == [s["cycle"] for s in mined.data["shots"]]
    # the page's shot scores (Rust scorer) agree with goalmine.models' Python scorer
    doc = load_model(MODEL)
    want = score_model(doc, mine[doc["features"]])
    got = [s["score"] for s in given.data["shots"]]
    assert np.allclose(got, want, atol=1e-4)
    # a shot table of other matches only: no shots, and a warning that says so
    only_other = tmp_path / "other.parquet"
    data.write_shots(ex.shots[ex.shots["match_id"] != LOG.name.removesuffix(".rcg.gz")], only_other)
    none = build_replay(LOG, shots=only_other)
    assert none.shots == 0 and any("holds no shot of match" in w for w in none.warnings)


@needs_real
def test_names_cannot_break_out_of_the_page_data() -> None:
    import json

    from goalmine.view import render_html

    replay = build_replay(LOG)
    replay.data["teams"][0] = "</script><!-- /*{{js}}*/"
    page = render_html(replay)
    assert page.count("</script>") == 2, "only the data and the script elements close"
    start = page.index('type="application/json">') + len('type="application/json">')
    data = json.loads(page[start:page.index("</script>", start)])
    assert data["teams"][0] == "</script><!-- /*{{js}}*/"


@needs_real
def test_a_bad_model_file_is_refused_and_writes_no_page(tmp_path: Path) -> None:
    bad = tmp_path / "bad.model.json"
    bad.write_text("{not json")
    out = tmp_path / "r.html"
    result = CliRunner().invoke(app, ["view", str(LOG), "-o", str(out), "--model", str(bad)])
    assert result.exit_code == 2 and "model_file_not_json" in result.output
    assert not out.exists()
