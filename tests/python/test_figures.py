"""`threepoint demo`: the paper's figures as valid PNG files, the table, the missing-matplotlib hint."""

from __future__ import annotations

import os
import pty
import struct
import subprocess
import sys

import numpy as np
import pytest
from cli_helpers import command, run

import threepoint as tp
from threepoint import figures

FILES = [name for name, _ in figures.FIGURES]


def png_size(data: bytes) -> tuple[int, int]:
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG signature"
    length, kind = struct.unpack(">I4s", data[8:16])
    assert kind == b"IHDR" and length == 13
    w, h = struct.unpack(">II", data[16:24])
    assert data[-8:-4] == b"IEND", "truncated PNG"
    return w, h


@pytest.fixture(scope="module")
def demo(tmp_path_factory):
    out = tmp_path_factory.mktemp("demo")
    r = run("demo", "--out", str(out))
    return out, r


def test_demo_writes_the_figures(demo):
    out, r = demo
    assert r.returncode == 0, r.stderr
    assert sorted(p.name for p in out.iterdir()) == sorted(FILES)
    for name in FILES:
        data = (out / name).read_bytes()
        w, h = png_size(data)
        assert 600 <= w <= 3000 and 400 <= h <= 3000, (name, w, h)
        assert 20_000 < len(data) < 3_000_000, (name, len(data))
        assert str(out / name) in r.stdout


def test_demo_prints_the_bounds_table(demo):
    _, r = demo
    text = r.stdout
    assert "max chord deviation per segment" in text and "loop-free" in text
    for fig in ("fig1", "fig2", "fig3", "fig5", "fig6"):
        assert fig in text
    # the table's numbers are the library's: TPS alpha = 5 loops (ERRATA B2), alpha = 1 does not
    line5 = next(ln for ln in text.splitlines() if "TPS alpha=5" in ln)
    c5 = tp.ThreePointSpline(figures.FIG2_POINTS, alpha=5.0)
    assert line5.split()[-1] == "".join("y" if x else "n" for x in c5.loop_free) == "nnn"
    assert f"{c5.max_chord_deviation()[1]:.3f}" in line5


def test_figure_curves_follow_the_paper():
    # fig 2: eq. (4) at u = 1/3 is 5 times larger for alpha = 5 than for alpha = 1
    d1 = tp.ThreePointSpline(figures.FIG2_POINTS, alpha=1.0).max_chord_deviation()
    d5 = tp.ThreePointSpline(figures.FIG2_POINTS, alpha=5.0).max_chord_deviation()
    np.testing.assert_allclose(d5, 5 * d1, rtol=1e-12)
    # fig 5: the variable beta is 1 on the short segment and 0.5 on the long ones
    betas = figures.variable_beta(figures.ZIGZAG)
    lengths = np.linalg.norm(np.diff(figures.ZIGZAG, axis=0), axis=1)
    assert betas[np.argmin(lengths)] == 1.0 and np.count_nonzero(betas == 0.5) == len(betas) - 1
    # fig 6: the robot leaves the plan where it saw the obstacle and passes the evasion point, C1
    for method in ("tps", "catmull_rom"):
        run_ = figures.robot_run(method, samples=2000)
        assert np.min(np.linalg.norm(run_.actual - figures.EVASION, axis=1)) < 1e-2
        np.testing.assert_allclose(run_.planned.evaluate(run_.retarget_at), run_.retarget_point, atol=1e-9)
        step = np.linalg.norm(np.diff(run_.actual, axis=0), axis=1)
        assert np.max(step) < 0.05  # no jump in the driven path


def test_demo_without_matplotlib_says_how_to_get_it(tmp_path):
    blocker = tmp_path / "block"
    (blocker / "matplotlib").mkdir(parents=True)
    (blocker / "matplotlib" / "__init__.py").write_text("raise ImportError('blocked for the test')\n")
    env = {"PYTHONPATH": str(blocker) + os.pathsep + os.environ.get("PYTHONPATH", "")}
    r = run("demo", "--out", str(tmp_path / "out"), env=env)
    assert r.returncode == 1
    assert "pip install 'threepoint[plot]'" in r.stderr
    assert "max chord deviation per segment" in r.stdout  # the table still comes
    assert not (tmp_path / "out").exists()


def test_progress_bar_only_on_a_terminal(tmp_path):
    master, slave = pty.openpty()
    p = subprocess.Popen(command() + ["demo", "--out", str(tmp_path)], stdout=slave, stderr=slave, stdin=subprocess.DEVNULL,
                         env=dict(os.environ, MPLBACKEND="Agg"))
    os.close(slave)
    chunks = []
    while True:
        try:
            data = os.read(master, 4096)
        except OSError:
            break
        if not data:
            break
        chunks.append(data)
    assert p.wait(timeout=120) == 0
    os.close(master)
    text = b"".join(chunks).decode(errors="replace")
    assert "demo [" in text and "%" in text  # the bar
    _, r = tmp_path, run("demo", "--out", str(tmp_path / "2"))
    assert "demo [" not in r.stdout + r.stderr  # not when stdout is a pipe
