"""The command line's entry points and its handling of errors that are not goalmine's."""

import ast
import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from goalmine.errors import DatasetError
from goalmine.models import read_shots, resolve_features
from goalmine.testing import synthetic_shots, write_shots


def test_every_command_is_reachable_through_python_dash_m() -> None:
    # `python -m goalmine.cli` runs the module as __main__: commands declared after the
    # entry point block used to be missing ("No such command").
    for command in ("reproduce", "experiment", "train", "extract"):
        res = subprocess.run([sys.executable, "-m", "goalmine.cli", command, "--help"], capture_output=True, text=True)
        assert res.returncode == 0, res.stderr


def test_an_unwritable_output_is_a_message_not_a_traceback(tmp_path: Path) -> None:
    data = tmp_path / "shots.parquet"
    write_shots(synthetic_shots(400, seed=1, n_matches=8), data)
    blocker = tmp_path / "file"
    blocker.write_text("")
    res = subprocess.run([sys.executable, "-m", "goalmine.cli", "train", str(data), "--model", "kok-lda",
                          "-o", str(blocker / "model.json")], capture_output=True, text=True)
    assert res.returncode == 2
    assert "os_error" in res.stderr and "Traceback" not in res.stderr


def test_only_shot_variables_can_be_features(tmp_path: Path) -> None:
    data = tmp_path / "shots.parquet"
    write_shots(synthetic_shots(200, seed=1, n_matches=4), data)
    shots = read_shots(data)
    for leaky in ("goal", "cycle", "outcome_cycle"):
        if leaky in shots.frame.columns:
            with pytest.raises(DatasetError, match="unknown feature"):
                resolve_features(leaky, shots)


HEAVY = ("numpy", "pandas", "pyarrow", "matplotlib", "scipy", "sklearn")


def _modules_loaded_by(argv: list[str], names: tuple[str, ...]) -> list[str]:
    """Which of ``names`` are imported once the command line has run ``argv`` (in a fresh process)."""
    probe = (f"import sys\nsys.argv = ['goalmine', *{argv!r}]\nfrom goalmine.cli import main\n"
             "try:\n    main()\nexcept SystemExit:\n    pass\n"
             f"print(sorted(m for m in {names!r} if m in sys.modules))")
    run = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    return list(ast.literal_eval(run.stdout.strip().splitlines()[-1]))


def test_the_command_line_loads_no_heavy_library_until_a_command_needs_it(tmp_path: Path) -> None:
    """`goalmine --help`, `goalmine version` and `goalmine log info` must start at once: none loads
    numpy, pandas, pyarrow, matplotlib, scipy or scikit-learn."""
    from goalmine import play

    match = play.play_match("weak", "weak", 1, "v19", tmp_path, False, 40)
    assert match.rcg is not None
    for argv in (["--help"], ["version"], ["log", "--help"], ["log", "info", str(match.rcg)]):
        assert _modules_loaded_by(argv, HEAVY) == [], argv


def test_version_is_answered_without_typer_and_says_what_the_typer_command_says(runner: CliRunner) -> None:
    assert _modules_loaded_by(["version"], ("typer", "rich")) == []
    fast = subprocess.run([sys.executable, "-m", "goalmine.cli", "version"], capture_output=True, text=True, check=True)
    from goalmine.cli import app

    assert fast.stdout == runner.invoke(app, ["version"]).stdout
    assert fast.stdout.startswith("goalmine ") and "build)" in fast.stdout


def test_each_command_is_registered_by_the_module_main_loads_for_it() -> None:
    """`main` imports only COMMAND_MODULES[argv[1]] for a listed command: that module must be the one
    whose functions the command (or every command of the group) runs. An unlisted command still
    works (main then loads every command)."""
    import typer.main

    from goalmine.cli import COMMAND_MODULES, app

    group = typer.main.get_command(app)
    assert isinstance(group, typer.main.TyperGroup)
    for name, command in group.commands.items():
        if name not in COMMAND_MODULES:
            continue
        commands = list(getattr(command, "commands", {}).values()) or [command]
        modules = {c.callback.__module__ for c in commands if c.callback is not None}
        assert modules == {f"goalmine.cli.{COMMAND_MODULES[name]}"}, (name, modules)
    assert set(COMMAND_MODULES) <= set(group.commands)


def test_a_command_runs_with_only_its_module_loaded(tmp_path: Path) -> None:
    from goalmine import play

    match = play.play_match("weak", "weak", 1, "v19", tmp_path, False, 40)
    run = subprocess.run([sys.executable, "-m", "goalmine.cli", "log", "info", "--json", str(match.rcg)],
                         capture_output=True, text=True, check=True)
    assert '"frames"' in run.stdout
    # `log info FILES` itself is answered without typer (below); its --help goes through typer
    loaded = _modules_loaded_by(["log", "info", "--help"], ("goalmine.cli.data", "goalmine.cli.play"))
    assert loaded == ["goalmine.cli.data"]


def _through_typer(args: list[str]) -> subprocess.CompletedProcess[str]:
    """``goalmine ARGS`` run by the typer app, bypassing :func:`goalmine.cli.main`'s fast paths."""
    probe = (f"import sys\nsys.argv = ['goalmine', *{args!r}]\nimport goalmine.cli.data\n"
             "from goalmine.cli.app import main\nmain()")
    return subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True)


def test_log_info_is_answered_without_typer_and_prints_what_the_typer_command_prints(tmp_path: Path) -> None:
    from goalmine import play

    match = play.play_match("weak", "weak", 1, "v19", tmp_path, False, 40)
    assert match.rcg is not None
    malformed = tmp_path / "malformed.rcg"
    malformed.write_bytes(open(match.rcg, "rb").read()[:2000] + b"\n(show 12 ((b) nonsense\n(playmode 13 play_on)\n")
    missing = tmp_path / "missing.rcg"
    assert _modules_loaded_by(["log", "info", str(match.rcg)], ("typer", "rich", "goalmine.cli.data")) == []
    cases = [[str(match.rcg)], ["--json", str(match.rcg)], [str(match.rcg), str(missing), "--json"],
             [str(malformed), str(match.rcg)], ["--lenient", str(malformed)], [str(malformed), "--lenient", "--json"]]
    for args in cases:
        fast = subprocess.run([sys.executable, "-m", "goalmine.cli", "log", "info", *args], capture_output=True,
                              text=True)
        slow = _through_typer(["log", "info", *args])
        assert (fast.returncode, fast.stdout, fast.stderr) == (slow.returncode, slow.stdout, slow.stderr), args
    failed = subprocess.run([sys.executable, "-m", "goalmine.cli", "log", "info", str(missing)], capture_output=True,
                            text=True)
    assert failed.returncode == 2 and failed.stdout == "" and failed.stderr.startswith("error (")
    warned = subprocess.run([sys.executable, "-m", "goalmine.cli", "log", "info", "--lenient", str(malformed)],
                            capture_output=True, text=True, check=True)
    assert "  warning: " in warned.stdout and "\x1b[" not in warned.stdout


def test_only_the_plain_form_of_log_info_takes_the_fast_path() -> None:
    from goalmine.cli.log_info import fast_argv

    assert fast_argv(["log", "info", "a.rcg", "--json", "b.rcg"]) == ([Path("a.rcg"), Path("b.rcg")], True, False)
    assert fast_argv(["log", "info", "--lenient", "a.rcg"]) == ([Path("a.rcg")], False, True)
    for args in (["log", "info"], ["log", "info", "--json"], ["log", "info", "a.rcg", "--help"],
                 ["log", "info", "--no-lenient", "a.rcg"], ["log", "info", "--", "a.rcg"], ["log", "--help"],
                 ["extract", "a.rcg"]):
        assert fast_argv(args) is None, args


def test_help_loads_neither_markdown_nor_progress_bars() -> None:
    """typer's rich help imports rich.markdown (markdown-it, pygments) and every command module the
    progress display; `goalmine --help` needs neither, and they are a fifth of its start-up."""
    for argv in (["--help"], ["log", "--help"]):
        assert _modules_loaded_by(argv, ("markdown_it", "rich.progress")) == [], argv


def test_the_markdown_stand_in_builds_the_real_markdown() -> None:
    probe = ("import goalmine.cli.app, rich.markdown\n"
             "md = rich.markdown.Markdown('# title')\n"
             "import markdown_it, rich.markdown as real\n"
             "assert type(md) is real.Markdown and real.__file__.endswith('markdown.py')\n"
             "from rich.console import Console\n"
             "c = Console(record=True, width=40)\nc.print(md)\nassert 'title' in c.export_text()\n")
    subprocess.run([sys.executable, "-c", probe], check=True)
