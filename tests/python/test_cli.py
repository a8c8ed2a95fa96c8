"""The command line on real files, stdin and stdout, and a live stream through a pipe."""

from __future__ import annotations

import os
import queue
import subprocess
import sys
import threading
import time

import numpy as np
import pytest
from cli_helpers import SCRIPT, command, read_csv, run

import threepoint as tp

POINTS = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 3.0], [4.0, 0.0], [6.0, 1.0]])
TIMES = np.array([0.0, 0.5, 1.5, 2.0, 3.5])


def write_csv(path, header, rows):
    path.write_text(",".join(header) + "\n" + "".join(",".join(repr(float(x)) for x in r) + "\n" for r in rows))


def test_entry_point_is_installed():
    assert SCRIPT.exists(), "pip install . installs the `threepoint` command"
    r = run("--version")
    assert r.returncode == 0 and r.stdout.strip() == f"threepoint {tp.__version__}"


@pytest.mark.parametrize(("method", "opts", "cls", "kw"), [
    ("tps", ["--beta", "0.5"], tp.ThreePointSpline, {"beta": 0.5}),
    ("cr", ["--alpha", "0.5"], tp.CatmullRomSpline, {"alpha": 0.5}),
    ("tps", [], tp.ThreePointSpline, {}),
])
def test_interpolate_files(tmp_path, method, opts, cls, kw):
    src, dst = tmp_path / "in.csv", tmp_path / "out.csv"
    write_csv(src, ["x", "y"], POINTS)
    r = run("interpolate", str(src), "-o", str(dst), "--method", method, "--per-segment", "8", "--precision", "17", *opts)
    assert r.returncode == 0, r.stderr
    assert "wrote 33 samples of 4 segments" in r.stdout
    header, data = read_csv(dst.read_text())
    assert header == ["t", "x", "y"]
    assert data.shape == (4 * 8 + 1, 3)
    np.testing.assert_allclose(data[::8, 1:], POINTS, atol=1e-12)  # through every control point
    c = cls(POINTS, **kw)
    np.testing.assert_allclose(data[:, 0], c.sample(8, return_t=True)[0], rtol=1e-15)
    np.testing.assert_allclose(data[:, 1:], c.evaluate(data[:, 0]), atol=1e-12)


def test_interpolate_stdin_stdout_with_time_column():
    text = "x,when,y\n" + "".join(f"{p[0]},{t},{p[1]}\n" for p, t in zip(POINTS, TIMES))
    r = run("interpolate", "-", "-o", "-", "--time-column", "when", "--per-segment", "4", "--precision", "17",
            stdin=text)
    assert r.returncode == 0, r.stderr
    header, data = read_csv(r.stdout)
    assert header == ["when", "x", "y"]
    np.testing.assert_allclose(data[::4, 0], TIMES)  # knots are the times
    np.testing.assert_allclose(data[::4, 1:], POINTS, atol=1e-12)
    np.testing.assert_allclose(data[:, 1:], tp.ThreePointSpline(POINTS, times=TIMES).evaluate(data[:, 0]), atol=1e-12)


def test_interpolate_columns_and_whitespace(tmp_path):
    src = tmp_path / "in.txt"
    src.write_text("# a comment\nid x y z\n" + "".join(f"{i} {p[0]} {p[1]} 7\n" for i, p in enumerate(POINTS)))
    r = run("interpolate", str(src), "-o", "-", "--columns", "x,y", "--per-segment", "1")
    assert r.returncode == 0, r.stderr
    header, data = read_csv(r.stdout)
    assert header == ["t", "x", "y"]
    np.testing.assert_allclose(data[:, 1:], POINTS)


def test_interpolate_plot(tmp_path):
    src, png = tmp_path / "in.csv", tmp_path / "plot.png"
    write_csv(src, ["x", "y"], POINTS)
    r = run("interpolate", str(src), "-o", str(tmp_path / "o.csv"), "--plot", str(png))
    assert r.returncode == 0, r.stderr
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000


@pytest.mark.parametrize(("text", "args", "pattern"), [
    ("1,2\n3,4\n", [], r"<stdin>:1: expected a header line with the column names, got numbers"),
    ("x,y\n1,2\n3\n", [], r"<stdin>:3: expected 2 values, got 1"),
    ("x,y\n1,2\n3,abc\n", [], r"<stdin>:3: 'abc' is not a number"),
    ("a,b,c,d,e\n1,2,3,4,5\n1,2,3,4,6\n", [], r"5 coordinate columns; threepoint takes 1 to 4"),
    ("x,y\n1,2\n", [], r"points: need at least 2 control points, got 1"),
    ("x,y\n1,2\n3,4\n", ["--time-column", "t"], r"no column 't' for --time-column \(columns: x, y\)"),
    ("t,x\n0,1\n0,2\n", ["--time-column", "t"], r"times: must increase strictly"),
    ("x,y\n1,2\n3,4\n", ["--per-segment", "0"], r"--per-segment: must be at least 1, got 0"),
])
def test_interpolate_errors(text, args, pattern):
    r = run("interpolate", "-", "-o", "-", *args, stdin=text)
    assert r.returncode == 2
    assert r.stdout == ""
    import re

    assert re.search(pattern, r.stderr), r.stderr
    assert r.stderr.startswith("threepoint interpolate: ")


def test_interpolate_missing_file(tmp_path):
    r = run("interpolate", str(tmp_path / "nope.csv"), "-o", "-")
    assert r.returncode == 2 and "cannot read" in r.stderr


def test_interpolate_usage_errors():
    r = run("interpolate", "-", "-o", "-", "--alpha", "1", "--beta", "0.5", stdin="x\n1\n2\n")
    assert r.returncode == 2 and "not allowed with argument" in r.stderr


# ---- the stream filter ------------------------------------------------------------------------
class Live:
    """`threepoint stream` with a pipe on each side; stdout lines are collected by a thread."""

    def __init__(self, *args: str):
        env = dict(os.environ, PYTHONUNBUFFERED="0")
        self.p = subprocess.Popen(command() + ["stream", *args], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                  stderr=subprocess.PIPE, text=True, bufsize=1, env=env)
        self.lines: queue.Queue[str] = queue.Queue()
        self.errors: queue.Queue[str] = queue.Queue()
        threading.Thread(target=self._pump, args=(self.p.stdout, self.lines), daemon=True).start()
        threading.Thread(target=self._pump, args=(self.p.stderr, self.errors), daemon=True).start()

    @staticmethod
    def _pump(f, q):
        for line in f:
            q.put(line.rstrip("\n"))

    def send(self, text: str) -> None:
        self.p.stdin.write(text)
        self.p.stdin.flush()

    def take(self, n: int, q=None, timeout: float = 20.0) -> list[str]:
        q = q or self.lines
        out, end = [], time.monotonic() + timeout
        while len(out) < n:
            try:
                out.append(q.get(timeout=max(0.01, end - time.monotonic())))
            except queue.Empty:
                raise AssertionError(f"waited {timeout}s for {n} lines, got {out}") from None
        return out

    def close(self) -> int:
        self.p.stdin.close()
        return self.p.wait(timeout=30)


def rows(lines):
    return np.array([[float(x) for x in ln.split(",")] for ln in lines])


def test_stream_output_appears_before_the_input_ends():
    live = Live("--beta", "0.5", "--rate", "4")
    try:
        live.send("x,y\n")
        assert live.take(1) == ["t,x,y"]
        live.send("0,0\n3,4\n")  # |D| = 5: one segment of length sqrt(5)
        first = rows(live.take(int(np.floor(5**0.5 * 4)) + 1))  # t = 0, 0.25, ..., <= sqrt(5)
        time.sleep(0.3)  # a pause: nothing more may come until the next point
        assert live.lines.empty()
        live.send("3,4\n")  # a repeated point under the power rule: skipped, still no output
        live.send("oops\n")  # a bad line: reported with its number, the stream goes on
        assert "line 5" in live.take(1, live.errors)[0]
        live.send("7,1\n")
        more = live.take(1)
        assert live.p.poll() is None  # still running: the output came before the input ended
    finally:
        assert live.close() == 0
    c = tp.ThreePointSpline([[0, 0], [3, 4], [7, 1]], beta=0.5)
    np.testing.assert_allclose(first[:, 1:], c.evaluate(first[:, 0]), atol=1e-9)
    np.testing.assert_allclose(rows(more)[:, 1:], c.evaluate(rows(more)[:, 0]), atol=1e-9)


def test_stream_timed_cr_equals_batch_and_finishes():
    text = "when,x,y\n" + "".join(f"{t},{p[0]},{p[1]}\n" for p, t in zip(POINTS, TIMES))
    r = run("stream", "--method", "cr", "--beta", "0.5", "--time-column", "when", "--rate", "10", "--precision", "17",
            stdin=text.replace("when,", "when,"))
    # --beta and --time-column are exclusive: argparse says so
    assert r.returncode == 2 and "not allowed with argument" in r.stderr
    r = run("stream", "--method", "cr", "--time-column", "when", "--rate", "10", "--precision", "17", stdin=text)
    assert r.returncode == 0, r.stderr
    header, data = read_csv(r.stdout)
    assert header == ["when", "x", "y"]
    np.testing.assert_allclose(data[:, 0], np.arange(36) / 10, atol=1e-12)  # to the last time, after finish
    c = tp.CatmullRomSpline(POINTS, times=TIMES)
    np.testing.assert_allclose(data[:, 1:], c.evaluate(data[:, 0]), atol=1e-9)


def test_stream_headerless_and_bad_lines():
    r = run("stream", "--rate", "1", stdin="0 0\n1 1\n1 x\n2\n3 3\n")
    assert r.returncode == 0
    header, data = read_csv(r.stdout)
    assert header == ["t", "x0", "x1"]
    np.testing.assert_allclose(data[:, 0], [0, 1, 2])
    assert "line 3: 'x' is not a number" in r.stderr
    assert "line 4: expected 2 values, got 1" in r.stderr


def test_stream_bad_rate():
    r = run("stream", "--rate", "0", stdin="")
    assert r.returncode == 2 and "--rate: must be a finite number > 0, got 0" in r.stderr


@pytest.mark.parametrize(("command", "args", "pattern"), [
    ("interpolate", ["--precision", "-1"], r"--precision: must be 1 to 40 significant digits, got '-1'"),
    ("interpolate", ["--precision", "0"], r"--precision: must be 1 to 40 significant digits"),
    ("stream", ["--precision", "x"], r"--precision: must be 1 to 40 significant digits, got 'x'"),
    ("stream", ["--rate", "inf"], r"--rate: must be a finite number > 0, got inf"),
    ("stream", ["--rate", "nan"], r"--rate: must be a finite number > 0, got nan"),
])
def test_bad_options_are_named_and_write_nothing(command, args, pattern, tmp_path):
    import re

    out = tmp_path / "out.csv"
    cmd = ["interpolate", "-", "-o", str(out)] if command == "interpolate" else ["stream"]
    r = run(*cmd, *args, stdin="x,y\n0,0\n1,2\n3,3\n")
    assert r.returncode == 2, r.stderr
    assert re.search(pattern, r.stderr), r.stderr
    assert "Traceback" not in r.stderr and r.stdout == "" and not out.exists()


def test_a_byte_order_mark_is_not_part_of_the_header(tmp_path):
    f = tmp_path / "bom.csv"
    f.write_bytes("\ufeffx,y\n0,0\n1,2\n3,3\n".encode("utf-8"))
    r = run("interpolate", str(f), "-o", "-", "--columns", "x,y", "--per-segment", "2")
    assert r.returncode == 0, r.stderr
    assert r.stdout.splitlines()[0] == "t,x,y"
    s = run("stream", "--columns", "x,y", stdin="\ufeffx,y\n0,0\n1,2\n3,3\n")
    assert s.returncode == 0, s.stderr
    assert s.stdout.splitlines()[0] == "t,x,y"


def test_input_that_is_not_utf8_is_an_error_not_a_traceback(tmp_path):
    f = tmp_path / "latin1.csv"
    f.write_bytes(b"x,y\n0,0\n1,\xe92\n")
    r = run("interpolate", str(f), "-o", "-")
    assert r.returncode == 2 and "not UTF-8 text" in r.stderr and "Traceback" not in r.stderr, r.stderr


def test_a_coordinate_named_t_keeps_its_name_and_the_parameter_gets_another():
    r = run("interpolate", "-", "-o", "-", "--per-segment", "2", stdin="t,y\n0,0\n1,2\n3,3\n")
    assert r.returncode == 0, r.stderr
    header, data = read_csv(r.stdout)
    assert header == ["t_", "t", "y"]
    # the coordinate column interpolates the input's values at the knots 0, 1, 2 (uniform TPS)
    np.testing.assert_allclose(data[::2, 1], [0, 1, 3])
