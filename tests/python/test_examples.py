"""The numbered examples: each Python example runs and prints exactly what its C++ twin prints
(examples/cpp, built by `make build` into build/examples/cpp; THREEPOINT_CPP_EXAMPLES overrides)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import ROOT

EXAMPLES = sorted(p.stem for p in (ROOT / "examples" / "python").glob("[0-9][0-9]_*.py"))
CPP_DIR = Path(os.environ.get("THREEPOINT_CPP_EXAMPLES", ROOT / "build" / "examples" / "cpp"))


def run_python(name: str) -> str:
    r = subprocess.run([sys.executable, str(ROOT / "examples" / "python" / f"{name}.py")], capture_output=True,
                       text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    return r.stdout


def test_there_are_three_examples():
    assert EXAMPLES == ["01_quickstart", "02_robot_retarget", "03_network_smoothing"]


@pytest.mark.parametrize("name", EXAMPLES)
def test_example_matches_cpp(name):
    out = run_python(name)
    assert out.strip()
    exe = CPP_DIR / name
    if not exe.exists():
        pytest.skip(f"{exe} is not built (make build); the Python example ran")
    want = subprocess.run([str(exe)], capture_output=True, text=True, timeout=120, check=True).stdout
    assert out == want
