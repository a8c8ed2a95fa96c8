"""Hypothesis strategies: control points with their method and knot rule."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from hypothesis import assume
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

import threepoint as tp


@dataclass
class Config:
    points: np.ndarray
    method: str  # "tps" or "catmull_rom"
    rule: str  # "uniform", "power" or "times"
    value: object  # alpha, beta or the times

    def kwargs(self, scale: float = 1.0) -> dict:
        name = {"uniform": "alpha", "power": "beta", "times": "times"}[self.rule]
        return {name: self.value}

    def build(self, points=None, dtype=np.float64) -> tp.Curve:
        cls = tp.ThreePointSpline if self.method == "tps" else tp.CatmullRomSpline
        p = self.points if points is None else points
        return cls(np.asarray(p, dtype=dtype), **self.kwargs())


def well_spread(points: np.ndarray, min_len: float = 1e-2) -> bool:
    return bool(np.all(np.linalg.norm(np.diff(points, axis=0), axis=1) > min_len))


@st.composite
def configs(draw, methods=("tps", "catmull_rom"), rules=("uniform", "power", "times"), min_points=2, max_points=7,
            dims=(1, 2, 3, 4), per_segment=True):
    n = draw(st.integers(min_points, max_points))
    dim = draw(st.sampled_from(dims))
    pts = draw(arrays(np.float64, (n, dim), elements=st.floats(-100, 100, allow_nan=False, allow_infinity=False)))
    assume(well_spread(pts, 1e-1))
    method = draw(st.sampled_from(methods))
    rule = draw(st.sampled_from(rules))
    if rule == "uniform":
        if per_segment and draw(st.booleans()):
            value = draw(st.lists(st.floats(0.1, 3.0), min_size=n - 1, max_size=n - 1))
        else:
            value = draw(st.floats(0.1, 3.0))
    elif rule == "power":
        if per_segment and draw(st.booleans()):
            value = draw(st.lists(st.floats(0.0, 1.5), min_size=n - 1, max_size=n - 1))
        else:
            value = draw(st.floats(0.0, 1.5))
    else:
        t0 = draw(st.floats(-10, 10))
        gaps = draw(st.lists(st.floats(0.1, 3.0), min_size=n - 1, max_size=n - 1))
        value = np.concatenate([[t0], t0 + np.cumsum(gaps)])
    return Config(pts, method, rule, value)


def random_rotation(rng: np.random.Generator, dim: int) -> np.ndarray:
    q, r = np.linalg.qr(rng.normal(size=(dim, dim)))
    return q * np.sign(np.diag(r))


def horner_end(coef: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """F(1) and dF/dw(1) of Horner coefficients c0 + w (c1 + w (c2 + w c3)), per segment."""
    return coef.sum(axis=1), coef[:, 1] + 2 * coef[:, 2] + 3 * coef[:, 3]
