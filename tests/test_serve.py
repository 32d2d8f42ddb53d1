"""goalmine serve from Python: a raw UDP client plays a short auto-mode match against it."""

from __future__ import annotations

import queue
import socket
import threading
from pathlib import Path

from typer.testing import CliRunner

from goalmine import logs
from goalmine.cli import app
from goalmine.serve import ServeReport, serve


def _client(port: int) -> tuple[socket.socket, tuple[str, int], str]:
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.settimeout(3.0)
    s.sendto(b"(init Pyteam (version 19))\0", ("127.0.0.1", port))
    data, server = s.recvfrom(16384)
    return s, server, data.rstrip(b"\0").decode()


def test_a_short_synch_match_through_udp(tmp_path: Path) -> None:
    ports: queue.Queue[tuple[int, int, int]] = queue.Queue()
    result: list[ServeReport] = []

    def run() -> None:
        result.append(serve(host="127.0.0.1", port=0, coach_port=0, olcoach_port=0, synch=True, auto=True,
                            players=1, kick_off_wait=1, half_time=1, log_dir=tmp_path,
                            on_ready=lambda p, t, o: ports.put((p, t, o))))

    thread = threading.Thread(target=run)
    thread.start()
    player_port, _, _ = ports.get(timeout=10)
    sock, server, reply = _client(player_port)
    assert reply == "(init l 1 before_kick_off)"
    assert server[1] != player_port, "the reply comes from the client's own socket"
    heard: list[str] = []
    try:
        while True:
            msg = sock.recvfrom(16384)[0].rstrip(b"\0").decode()
            if msg.startswith("(hear"):
                heard.append(msg)
            if msg == "(think)":
                sock.sendto(b"(dash 60)(done)\0", server)
    except TimeoutError:
        pass
    thread.join(timeout=10)
    (report,) = result
    assert report.finished and report.cycles == 20 and report.teams == ("Pyteam", "")
    # rcssserver's default extra halves need two teams: with one, normal time ends the match.
    assert "(hear 0 referee kick_off_l)" in heard and "(hear 20 referee time_up_without_a_team)" in heard
    assert report.rcg is not None and report.rcl is not None
    game = logs.read(report.rcg)
    assert len(game.frames) >= 20


def test_serve_command_is_registered() -> None:
    out = CliRunner().invoke(app, ["serve", "--help"])
    assert out.exit_code == 0
    for option in ("--port", "--coach-port", "--olcoach-port", "--synch", "--profile", "--fullstate-l", "--fullstate-r",
                   "--seed", "--log", "--auto", "--half-time"):
        assert option in out.output


def test_ctrl_c_stops_the_server_and_closes_its_logs(tmp_path: Path) -> None:
    import signal
    import subprocess
    import sys
    import time

    proc = subprocess.Popen([sys.executable, "-m", "goalmine.cli", "serve", "--port", "0", "--coach-port", "0",
                             "--olcoach-port", "0", "--host", "127.0.0.1", "--log", str(tmp_path)],
                            stderr=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    assert proc.stderr is not None
    line = proc.stderr.readline()
    assert "players and monitors on 127.0.0.1:" in line, line
    port = int(line.split("127.0.0.1:")[1].split(",")[0])
    sock, _, reply = _client(port)
    assert reply == "(init l 1 before_kick_off)"
    time.sleep(0.3)
    proc.send_signal(signal.SIGINT)
    out, errs = proc.communicate(timeout=10)
    assert proc.returncode == 130, errs
    assert "stopped (Ctrl-C)" in errs
    assert not (tmp_path / "incomplete.rcg").exists()
    assert len(list(tmp_path.glob("*.rcg"))) == 1 and len(list(tmp_path.glob("*.rcl"))) == 1
    sock.close()
