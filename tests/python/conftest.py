"""Shared helpers of the Python tests: the golden vectors and small point sets."""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

import numpy as np
import pytest
from hypothesis import settings

ROOT = Path(__file__).resolve().parents[2]
VECTORS = ROOT / "tests" / "vectors"

# Property tests: a short run in the test command, a long one by hand (THREEPOINT_HYPOTHESIS=ci|long).
settings.register_profile("ci", max_examples=40, deadline=None, derandomize=True)
settings.register_profile("long", max_examples=2000, deadline=None)
settings.load_profile(os.environ.get("THREEPOINT_HYPOTHESIS", "ci"))


def num(x):
    """A number of the vector files: non-finite values are the strings 'nan', 'inf', '-inf'."""
    if isinstance(x, str):
        return {"nan": math.nan, "inf": math.inf, "-inf": -math.inf}[x]
    return float(x)


def nums(x):
    """A number or a (nested) list of them, as float64 (a list stays a list shape)."""
    if isinstance(x, list):
        return np.array([nums(v) for v in x], dtype=np.float64) if x else np.zeros((0,))
    return num(x)


def load_vectors(name: str) -> dict:
    path = VECTORS / name
    if not path.exists():
        raise FileNotFoundError(f"the golden vectors tests/vectors/{name} are missing (reference/generate.py writes them)")
    with open(path) as f:
        return json.load(f)


def case_ids(cases):
    return [c["name"] for c in cases]
