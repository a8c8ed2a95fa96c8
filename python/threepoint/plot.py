"""matplotlib helpers: a curve, its control points, its chord-deviation envelope, its speed.

matplotlib is an optional extra: ``pip install 'threepoint[plot]'``. Every curve value drawn here
comes from the C++ core (sample, max_chord_deviation, chord_distance); this module only draws.
Plots of curves use the first two coordinates.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .curve import Curve

INSTALL_HINT = "matplotlib is not installed; install it with: pip install 'threepoint[plot]' (in a checkout: pip install '.[plot]')"


def require_matplotlib():
    """Import matplotlib with the Agg backend (files, no display), or raise ImportError with the install hint."""
    try:
        import matplotlib
    except ImportError:
        raise ImportError(INSTALL_HINT) from None
    if matplotlib.get_backend().lower() != "agg":
        try:
            matplotlib.use("Agg")
        except Exception:  # a backend is already in use interactively: leave it
            pass
    import matplotlib.pyplot as plt

    return plt


def _axes(ax):
    if ax is not None:
        return ax
    return require_matplotlib().gca()


def _xy(a: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    a = np.asarray(a)
    if a.shape[-1] == 1:  # 1-D data: against the sample index
        return np.arange(a.shape[0]), a[:, 0]
    return a[:, 0], a[:, 1]


def plot_curve(curve: Curve, ax: Any = None, *, per_segment: int = 64, **style: Any):
    """The curve as a line (style goes to ``ax.plot``). Returns the Line2D."""
    ax = _axes(ax)
    x, y = _xy(curve.sample(per_segment))
    (line,) = ax.plot(x, y, **style)
    return line


def plot_control_points(points: Any, ax: Any = None, **style: Any):
    """The control points as open circles (as in the paper's figures)."""
    ax = _axes(ax)
    p = np.asarray(points)
    kw = {"marker": "o", "linestyle": "none", "markerfacecolor": "none", "markeredgecolor": "black", "markersize": 6}
    kw.update(style)
    x, y = _xy(p)
    (line,) = ax.plot(x, y, **kw)
    return line


def plot_chord_envelope(curve: Curve, ax: Any = None, **style: Any):
    """Per segment the band of half-width max_chord_deviation around the chord: the curve segment
    lies inside its band's strip (eq. 4 / 10). Returns the PolyCollection."""
    plt = require_matplotlib()
    from matplotlib.collections import PolyCollection

    ax = _axes(ax)
    p = curve.points[:, :2].astype(np.float64)
    d = curve.max_chord_deviation().astype(np.float64)
    chord = p[1:] - p[:-1]
    length = np.hypot(chord[:, 0], chord[:, 1])
    safe = np.where(length > 0, length, 1.0)
    normal = np.stack([-chord[:, 1], chord[:, 0]], axis=1) / safe[:, None] * d[:, None]
    quads = np.stack([p[:-1] + normal, p[1:] + normal, p[1:] - normal, p[:-1] - normal], axis=1)
    kw = {"facecolor": "0.85", "edgecolor": "none", "alpha": 0.6}
    kw.update(style)
    coll = PolyCollection(list(quads), **kw)
    ax.add_collection(coll)
    del plt
    return coll


def plot_speed(curve: Curve, ax: Any = None, *, per_segment: int = 64, **style: Any):
    """|dF/dt| against the curve parameter t (for a timed curve, the speed in time)."""
    ax = _axes(ax)
    t, v = curve.sample(per_segment, derivative=1, return_t=True)
    (line,) = ax.plot(t, np.linalg.norm(v, axis=1), **style)
    ax.set_xlabel("t")
    ax.set_ylabel("speed |dF/dt|")
    return line


def plot_chord_distance(curve: Curve, segment: int, ax: Any = None, *, samples: int = 200, **style: Any):
    """Distance of segment ``segment`` from its chord line against the local u in [0, 1]."""
    ax = _axes(ax)
    k = curve.knots.astype(np.float64)
    u = np.linspace(0.0, 1.0, samples)
    t = k[segment] + u * (k[segment + 1] - k[segment])
    (line,) = ax.plot(u, curve.chord_distance(t, outside="clamp"), **style)
    return line
