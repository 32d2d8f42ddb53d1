"""goalmine's team as rcssserver clients, and matches through server processes."""

from __future__ import annotations

import json
import socket
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from goalmine import net
from goalmine.cli import app
from goalmine.errors import NetError, ParamError


def _free_udp_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _stand_in_server(seconds: float) -> str:
    """A server that only binds its player port for a while (no protocol): enough for the runner's rows."""
    code = (f"import socket,time; s=socket.socket(socket.AF_INET, socket.SOCK_DGRAM); "
            f"s.bind(('127.0.0.1', {{port}})); time.sleep({seconds})")
    return f'{sys.executable} -c "{code}"'


def test_players_parse_ranges_in_order() -> None:
    assert net.parse_players("1-11") == list(range(1, 12))
    assert net.parse_players("1,3-5, 9") == [1, 3, 4, 5, 9]
    for bad in ("0-3", "5-2", "x", "12", ""):
        with pytest.raises(ValueError, match="players"):
            net.parse_players(bad)


def test_no_server_is_a_net_error_naming_the_address() -> None:
    port = _free_udp_port()
    with pytest.raises(NetError) as e:
        net.connect_team("mid", "Alone", port=port, players=[1], init_timeout=0.2)
    assert e.value.kind == "no_reply"
    assert f"127.0.0.1:{port}" in str(e.value)


def test_a_bad_team_name_is_a_param_error() -> None:
    with pytest.raises(ParamError) as e:
        net.connect_team("mid", "no spaces allowed", port=_free_udp_port(), init_timeout=0.2)
    assert e.value.kind == "options"


def test_team_connect_cli_reports_the_error(runner: CliRunner) -> None:
    result = runner.invoke(app, ["team", "connect", "--preset", "mid", "--team-name", "Alone", "--port",
                                 str(_free_udp_port()), "--init-timeout", "0.2"])
    assert result.exit_code == 2
    assert "no_reply" in result.output


def test_the_default_team_command_is_goalmine_team_connect() -> None:
    spec = net.match_spec("serve", None, "mid", "mid", 7, Path("/tmp/x"), cycles=200)
    assert " team connect --preset mid --team-name {team} --host {host} --port {port} --seed {seed}" in spec.left_cmd
    assert spec.teams == ("mid", "mid-2") and spec.fullstate == (True, True)
    assert "serve --port {port}" in spec.server_cmd and "--half-time {half_time}" in spec.server_cmd
    other = net.match_spec("inproc", "rcssserver server::synch_mode=true", "mid", "helios", 7, Path("/tmp/x"),
                           right_cmd="./start.sh -h {host} -p {port} -t {team}")
    assert other.fullstate == (True, False) and other.right_cmd.startswith("./start.sh")
    helios_in_serve = net.match_spec("serve", None, "helios", "mid", 7, Path("/tmp/x"), left_cmd="./start.sh")
    assert "--fullstate-r" in helios_in_serve.server_cmd and "--fullstate-l" not in helios_in_serve.server_cmd
    with pytest.raises(ValueError, match="server"):
        net.match_spec("nope", None, "mid", "mid", 7, Path("/tmp/x"))


def test_a_crashing_team_ends_its_match_with_a_row(tmp_path: Path) -> None:
    crash = net.ServerMatch(_stand_in_server(20), "false", "sleep 20", ("A", "B"), 1, tmp_path / "m0")
    silent = net.ServerMatch(_stand_in_server(0.3), "true", "true", ("A", "B"), 2, tmp_path / "m1")
    rows = net.play_server_matches([crash, silent], workers=2)
    assert [r.status for r in rows] == ["left_crashed", "server_failed"]
    assert "exit code 1" in rows[0].detail and rows[0].seconds < 15
    assert "without writing a game log" in rows[1].detail


def test_match_cli_through_a_server_prints_the_row(runner: CliRunner, tmp_path: Path) -> None:
    result = runner.invoke(app, ["match", "--left", "mid", "--right", "mid", "--server-cmd",
                                 _stand_in_server(20) + " # {port}", "--left-cmd", "exit 3", "--log", str(tmp_path),
                                 "--json"])
    assert result.exit_code == 2, result.output
    row = json.loads(result.output.splitlines()[0])
    assert row["status"] == "left_crashed" and "exit code 3" in row["detail"]
    assert row["shots"] is None


def test_team_commands_need_a_server(runner: CliRunner) -> None:
    result = runner.invoke(app, ["match", "--left", "mid", "--right", "mid", "--left-cmd", "true"])
    assert result.exit_code != 0
    assert "need a server" in result.output



def _scripted_server(sock: socket.socket, players: int) -> None:
    """Answers each init from a socket of its own, then ends the game: what a player learns at the least."""
    for unum in range(1, players + 1):
        _, addr = sock.recvfrom(8192)
        own = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        own.bind(("127.0.0.1", 0))
        own.sendto(f"(init l {unum} before_kick_off)\0".encode(), addr)
        own.sendto(b"(hear 0 referee time_over)\0", addr)


def test_team_connect_json_against_a_scripted_server(runner: CliRunner) -> None:
    import threading

    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sock.bind(("127.0.0.1", 0))
    server = threading.Thread(target=_scripted_server, args=(sock, 3))
    server.start()
    result = runner.invoke(app, ["team", "connect", "--preset", "mid", "--team-name", "Scripted", "--port",
                                 str(sock.getsockname()[1]), "--players", "1-3", "--json"])
    server.join()
    assert result.exit_code == 0, result.output
    report = json.loads(result.output.splitlines()[-1])
    assert report["unums"] == [1, 2, 3] and report["side"] == "l" and report["finished"] is True


@pytest.mark.slow
def test_match_through_goalmine_serve_end_to_end(runner: CliRunner, tmp_path: Path) -> None:
    """`goalmine match --server serve`: goalmine serve and two `goalmine team connect` processes, the log mined."""
    result = runner.invoke(app, ["match", "--left", "strong", "--right", "novice", "--seed", "2", "--cycles", "200",
                                 "--server", "serve", "--log", str(tmp_path), "--json"])
    assert result.exit_code == 0, result.output
    row = json.loads(result.output.splitlines()[0])
    assert row["status"] == "ok" and row["cycles"] == 200 and row["players"] == [11, 11]
    assert row["log_teams"] == ["strong", "novice"] and row["rcl"] is not None
    reports = [net.team_report(row["left_output"]), net.team_report(row["right_output"])]
    assert [r["side"] for r in reports if r] == ["l", "r"] and all(r and r["finished"] for r in reports)
