"""Running the command line in a subprocess."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

SCRIPT = Path(sys.executable).parent / "threepoint"


def command() -> list[str]:
    """The installed entry point when it is there (pip install .), else python -m threepoint."""
    return [str(SCRIPT)] if SCRIPT.exists() else [sys.executable, "-m", "threepoint"]


def run(*args: str, stdin: str | None = None, env: dict | None = None, cwd=None) -> subprocess.CompletedProcess:
    e = dict(os.environ, **(env or {}))
    e.setdefault("MPLBACKEND", "Agg")
    return subprocess.run(command() + list(args), input=stdin, capture_output=True, text=True, timeout=120, env=e, cwd=cwd)


def read_csv(text: str):
    import numpy as np

    lines = [ln for ln in text.splitlines() if ln.strip()]
    header = lines[0].split(",")
    data = np.array([[float(x) for x in ln.split(",")] for ln in lines[1:]]).reshape(-1, len(header))
    return header, data
