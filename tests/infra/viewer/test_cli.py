"""``soccermdp replay`` and ``soccermdp figure`` from the command line: good runs and bad input."""

from __future__ import annotations

import asyncio
import json
import os
import signal
import socket
import subprocess
import sys
import urllib.request
from pathlib import Path
from typing import Any

import aiohttp
import pytest

from soccermdp.infra.cli import main
from soccermdp.infra.viewer import PortError, start_live_viewer, start_replay_viewer
from tests.infra.cli_process import sigint_as_a_terminal
from tests.infra.viewer import synthetic
from tests.infra.viewer.pixels import rgb
from tests.infra.viewer.test_figure import ATTACK

ROOT = Path(__file__).resolve().parents[3]


def run_cli(argv: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, str, str]:
    try:
        code = main(argv)
    except SystemExit as exc:
        code = int(exc.code or 0)
    out, err = capsys.readouterr()
    return code, out, err


def one_line_error(code: int, err: str, command: str, fragment: str) -> None:
    assert code == 2
    assert "Traceback" not in err
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) == 1, err
    assert lines[0].startswith(f"soccermdp {command}: error:"), err
    assert fragment in lines[0], err


@pytest.mark.parametrize(
    ("content", "fragment"),
    [
        (b"plain text, not a log", "not a match log"),
        (b"", "empty"),
        (b"\x1f\x8b\x08\x00\x00\x00", "truncated before its header"),
    ],
)
def test_replay_refuses_what_is_not_a_log(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], content: bytes, fragment: str
) -> None:
    path = tmp_path / "x.gz"
    path.write_bytes(content)
    code, _, err = run_cli(["replay", str(path), "--port", "0"], capsys)
    one_line_error(code, err, "replay", fragment)


def test_replay_refuses_another_version(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    objs = synthetic.lines(1.0)
    objs[0] = synthetic.header(version=7)
    path = synthetic.write(tmp_path / "v7.gz", objs)
    code, _, err = run_cli(["replay", str(path), "--port", "0"], capsys)
    one_line_error(code, err, "replay", "version 7")


def test_a_port_in_use_is_one_line_exit_2(synthetic_log: Path, capsys: pytest.CaptureFixture[str]) -> None:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen()
        port = s.getsockname()[1]
        code, _, err = run_cli(["replay", str(synthetic_log), "--port", str(port)], capsys)
        one_line_error(code, err, "replay", f"port {port} is already in use")
        with pytest.raises(PortError, match="already in use"):
            start_live_viewer(port=port)
    code, _, err = run_cli(["replay", str(synthetic_log), "--port", "70000"], capsys)
    one_line_error(code, err, "replay", "not a TCP port")


def test_replay_serves_the_page_until_interrupted(synthetic_log: Path) -> None:
    env = dict(os.environ, PYTHONUNBUFFERED="1")
    proc = subprocess.Popen(
        [sys.executable, "-m", "soccermdp.infra.cli", "replay", str(synthetic_log), "--port", "0"],
        cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
        preexec_fn=sigint_as_a_terminal,
    )
    try:
        assert proc.stdout is not None
        line = proc.stdout.readline()
        assert "serving" in line, line
        url = line.split(" at ")[1].split()[0]
        assert url.startswith("http://127.0.0.1:")
        with urllib.request.urlopen(url, timeout=10) as r:
            assert b'<canvas id="field">' in r.read()
        with urllib.request.urlopen(url + "static/viewer.js", timeout=10) as r:
            assert b"soccerViewer" in r.read()
    finally:
        proc.send_signal(signal.SIGINT)
        code = proc.wait(timeout=10)
    assert code == 130
    assert proc.stderr is not None
    assert "Traceback" not in proc.stderr.read()


def test_a_truncated_log_replays_up_to_its_last_complete_frame(tmp_path: Path) -> None:
    path = tmp_path / "cut.gz"
    objs = synthetic.lines(10.0)
    text = "".join(json.dumps(o) + "\n" for o in objs)
    cut = text[: text.index('"t": 6.1,') + 40]  # stops inside the frame at 6.1 s
    import gzip

    path.write_bytes(gzip.compress(cut.encode()))
    viewer = start_replay_viewer(path, port=0)

    async def talk() -> list[dict[str, Any]]:
        got: list[dict[str, Any]] = []
        async with aiohttp.ClientSession() as s, s.ws_connect(viewer.url + "ws") as ws:
            await ws.send_str(json.dumps({"cmd": "pause"}))
            await ws.send_str(json.dumps({"cmd": "seek", "t": 1e9}))
            while True:
                msg = json.loads((await asyncio.wait_for(ws.receive(), 10)).data)
                got.append(msg)
                if msg["type"] == "status" and any(m["type"] == "reset" for m in got):
                    return got

    try:
        msgs = asyncio.run(talk())
    finally:
        viewer.close()
    after = msgs[[m["type"] for m in msgs].index("reset") :]
    frames = [m for m in after if m["type"] == "frame"]
    assert frames[-1]["t"] == pytest.approx(6.0)
    status = msgs[-1]
    assert status["t1"] == pytest.approx(6.0)
    assert status["finished"] is True


def test_figure_from_a_situation_and_from_a_log(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], synthetic_log: Path
) -> None:
    sit = tmp_path / "s.json"
    sit.write_text(json.dumps(ATTACK))
    out = tmp_path / "a.png"
    code, stdout, err = run_cli(["figure", str(sit), "-o", str(out), "--heatmap", "own"], capsys)
    assert code == 0, err
    assert stdout.strip() == str(out)
    assert rgb(out.read_bytes()).shape[2] == 3
    out2 = tmp_path / "b.png"
    code, _, err = run_cli(["figure", "--log", str(synthetic_log), "--time", "3", "-o", str(out2)], capsys)
    assert code == 0, err
    assert out2.stat().st_size > 1000


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["{situation_bad}"], "gama"),
        (["{missing}"], "no such file"),
        (["{not_json}"], "invalid JSON"),
        ([], "give a situation file"),
        (["--log", "{log}"], "--time"),
        (["{situation}", "--log", "{log}", "--time", "1"], "not both"),
        (["--log", "{not_json}", "--time", "1"], "not a match log"),
        (["--log", "{log}", "--time", "1", "--robot", "9"], "no robot 9"),
        (["--log", "{log}", "--time", "99999"], "99999 s is past the end of the log (its frames span"),
        (["--log", "{log}", "--time", "-5"], "-5 s is before the start of the log"),
        (["{situation}", "-o", "{nodir}/x.png"], "cannot write"),
    ],
)
def test_figure_bad_input_is_one_line_exit_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], synthetic_log: Path, args: list[str], fragment: str
) -> None:
    bad = dict(ATTACK, gama=0.9)
    (tmp_path / "bad.json").write_text(json.dumps(bad))
    (tmp_path / "ok.json").write_text(json.dumps(ATTACK))
    (tmp_path / "nj.json").write_text("{not json")
    names = {
        "situation_bad": tmp_path / "bad.json", "missing": tmp_path / "missing.json",
        "not_json": tmp_path / "nj.json", "log": synthetic_log, "situation": tmp_path / "ok.json",
        "nodir": tmp_path / "no" / "such" / "dir",
    }
    argv = [a.format(**{k: str(v) for k, v in names.items()}) for a in args]
    if "-o" not in argv:
        argv += ["-o", str(tmp_path / "out.png")]
    code, _, err = run_cli(["figure", *argv], capsys)
    one_line_error(code, err, "figure", fragment)
    assert not (tmp_path / "out.png").exists()


def test_match_view_serves_the_live_page_and_the_match_finishes(tmp_path: Path) -> None:
    scenario = tmp_path / "playing.json"
    scenario.write_text(json.dumps({"phase": "playing", "ball": [0.0, 0.0]}), encoding="utf-8")
    env = dict(os.environ, PYTHONUNBUFFERED="1")
    cmd = [sys.executable, "-m", "soccermdp.infra.cli", "match", "--home", "chaser", "--away", "chaser",
           "--duration", "2", "--scenario", str(scenario), "--view", "--port", "0", "--json"]  # fmt: skip
    proc = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    try:
        assert proc.stderr is not None
        line = proc.stderr.readline()
        assert "viewer at http://127.0.0.1:" in line, line
        url = line.split(" at ")[1].strip()
        with urllib.request.urlopen(url, timeout=10) as r:  # served while the match plays at 1x
            assert b'<canvas id="field">' in r.read()
        out, err = proc.communicate(timeout=120)
    finally:
        proc.kill()
    assert proc.returncode == 0, err
    assert json.loads(out)["duration"] == 2.0
    assert "Traceback" not in err
