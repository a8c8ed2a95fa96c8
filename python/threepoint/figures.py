"""The paper's figures 1, 2, 3, 5 and 6 on built-in control points (``threepoint demo``).

Each figure function writes one PNG and returns the curves it drew, so that the demo can print
their chord deviations and loop guarantees. The control points are our own, chosen in the spirit
of the paper's figures. Every curve value comes from the C++ core.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import plot as tpplot
from .curve import CatmullRomSpline, Curve, ThreePointSpline
from .stream import Stream

# The paper's colours: CR red, TPS green / cyan / blue, variable beta magenta.
RED, GREEN, CYAN, BLUE, MAGENTA = "#d62728", "#2ca02c", "#17becf", "#1f3fbf", "#c020c0"

# Long segments, then a short one, then long ones again: TPS overshoots in the short segment
# (sect. 2), the recursive forms do not (sect. 3).
ZIGZAG = np.array([[0.0, 0.0], [3.0, 4.0], [7.0, 1.0], [7.8, 1.8], [11.0, 4.5], [14.0, 1.5], [17.0, 4.0]])
ZOOM_CENTER, ZOOM_RADIUS = np.array([7.4, 1.4]), 1.2

# Fig. 2: one segment after a previous one at an angle; alpha = 5 loops (alpha > 4, ERRATA B2).
FIG2_POINTS = np.array([[0.0, 0.0], [1.0, 2.0], [4.0, 2.0], [5.5, 0.5]])

# Fig. 6: the robot's waypoints; an obstacle appears near WAYPOINTS[3] while it drives segment 2.
WAYPOINTS = np.array([[0.0, 0.0], [3.0, 2.5], [6.5, 2.0], [9.5, 3.5], [12.5, 1.5], [15.5, 3.0]])
OBSTACLE = (8.9, 2.7, 1.3, 1.5)  # x, y, width, height of the gray rectangle
EVASION = np.array([9.0, 6.0])  # P_{r+1,new}
RETARGET_SEGMENT, RETARGET_FRACTION = 2, 0.5


@dataclass
class Drawn:
    """One curve of a figure, for the demo's table."""

    figure: str
    label: str
    curve: Curve


def _finish(fig, path: Path) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    import matplotlib.pyplot as plt

    plt.close(fig)


# ---- figure 1 --------------------------------------------------------------------------------
def figure1(path: Path) -> list[Drawn]:
    """Blending polynomials of TPS and CR (alpha = 0.5), and the difference-form polynomials of eq. (2).

    The weight of P_j is the curve through the unit vectors: with the identity as control points,
    coordinate j of segment 1 is the weight of P_j (the curves are linear in their points)."""
    plt = tpplot.require_matplotlib()
    eye = np.eye(4)
    tps = ThreePointSpline(eye, alpha=0.5)
    cr = CatmullRomSpline(eye, alpha=0.5)
    u = np.linspace(0.0, 1.0, 201)
    # H10, H11, H01 as coordinates: P0 = 0, P1 = e3, start tangent e1, end tangent e2
    basis = CatmullRomSpline(np.array([[0.0, 0, 0], [0, 0, 1]]), alpha=0.5, start=[1.0, 0, 0], end=[0.0, 1, 0])

    fig, axes = plt.subplots(2, 2, figsize=(10, 7.5))
    names = ["$P_{r-1}$", "$P_r$", "$P_{r+1}$", "$P_{r+2}$"]
    colours = [RED, GREEN, BLUE, CYAN]
    for ax, curve, title, count in ((axes[0, 0], tps, "Three-Point-Spline", 3), (axes[0, 1], cr, "Catmull-Rom", 4)):
        w = curve.evaluate(1.0 + u)  # segment 1 spans [1, 2]
        for j in range(count):
            ax.plot(u, w[:, j], color=colours[j], label=names[j])
        ax.set_title(f"{title}, alpha = 0.5: weight of each point")
        ax.axhline(0, color="0.6", lw=0.6)
        ax.set_xlabel("u")
        ax.legend(loc="upper left", fontsize=8)
    h = basis.evaluate(u)
    dh = basis.evaluate(u, derivative=1)
    labels = ["$u(u-1)^2$", "$u^2(u-1)$", "$u^2(3-2u)$"]
    for j, colour in enumerate((RED, BLUE, GREEN)):
        axes[1, 0].plot(u, h[:, j], color=colour, label=labels[j])
        axes[1, 1].plot(u, dh[:, j], color=colour, label="d/du " + labels[j])
    axes[1, 0].set_title("difference form, eq. (2)")
    axes[1, 1].set_title("their derivatives")
    for ax in axes[1]:
        ax.axhline(0, color="0.6", lw=0.6)
        ax.set_xlabel("u")
        ax.legend(loc="upper left", fontsize=8)
    fig.suptitle("Figure 1: blending polynomials")
    fig.tight_layout()
    _finish(fig, path)
    return [Drawn("fig1", "TPS alpha=0.5 (unit points)", tps), Drawn("fig1", "CR alpha=0.5 (unit points)", cr)]


# ---- figure 2 --------------------------------------------------------------------------------
def figure2(path: Path) -> list[Drawn]:
    """TPS with alpha = 1 (loop-free) and alpha = 5 (a loop) and their distance to the chord."""
    plt = tpplot.require_matplotlib()
    fig, axes = plt.subplots(2, 2, figsize=(10, 7.5), gridspec_kw={"height_ratios": [3, 2]})
    drawn = []
    seg = 1
    for col, alpha in enumerate((1.0, 5.0)):
        c = ThreePointSpline(FIG2_POINTS, alpha=alpha)
        drawn.append(Drawn("fig2", f"TPS alpha={alpha:g}", c))
        ax = axes[0, col]
        p = c.points
        ax.plot(*(np.vstack([p[seg], p[seg + 1]]).T), color="0.5", lw=0.8, ls="--", label="chord line l(t)")
        tpplot.plot_curve(c, ax, per_segment=200, color=BLUE, label=f"TPS, alpha = {alpha:g}")
        tpplot.plot_control_points(p, ax)
        # the extreme point of the distance (w = 1/3) and the tangent direction there
        d, w = c.max_chord_deviation(return_w=True)
        t = c.knots[seg] + w[seg] * (c.knots[seg + 1] - c.knots[seg])
        x, v = c.evaluate(t), c.evaluate(t, derivative=1)
        v = v / np.linalg.norm(v) * 1.0
        ax.annotate("", xy=x + v, xytext=x, arrowprops={"arrowstyle": "->", "color": RED})
        ax.plot(*x, "o", color=RED, ms=4)
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_title(f"alpha = {alpha:g}: " + ("0 <= alpha < 4, no loop" if alpha < 4 else "alpha > 4, a loop"))
        ax.legend(loc="lower center", fontsize=8)
        ax2 = axes[1, col]
        tpplot.plot_chord_distance(c, seg, ax2, color=BLUE)
        ax2.axvline(1 / 3, color=RED, lw=0.8, ls=":")
        ax2.set_xlabel("u (segment 1)")
        ax2.set_ylabel("distance to l(t)")
        ax2.set_title(f"max {d[seg]:.3f} at u = {w[seg]:.3f} (eq. 4)")
    fig.suptitle("Figure 2: TPS for different alphas")
    fig.tight_layout()
    _finish(fig, path)
    return drawn


# ---- figures 3 and 5 -------------------------------------------------------------------------
def figure3(path: Path) -> list[Drawn]:
    """CR with alpha = 0.5 against TPS with alpha = 0.5, 0.7 and 1 (uniform); zooms: both with those alphas."""
    main_cr = ("CR, alpha = 0.5", CatmullRomSpline(ZIGZAG, alpha=0.5), RED)
    cr_zoom = [(f"CR, alpha = {a:g}", CatmullRomSpline(ZIGZAG, alpha=a), c) for a, c in ((0.5, GREEN), (0.7, CYAN), (1.0, BLUE))]
    tps = [(f"TPS, alpha = {a:g}", ThreePointSpline(ZIGZAG, alpha=a), c) for a, c in ((0.5, GREEN), (0.7, CYAN), (1.0, BLUE))]
    _comparison(path, "Figure 3: CR and TPS, uniform parameterisations", main_cr, cr_zoom, tps)
    return [Drawn("fig3", label, c) for label, c, _ in [main_cr] + tps]


def _comparison(path: Path, title: str, main_cr, cr_zoom, tps, extra=None) -> None:
    """Left: the red CR curve and the TPS curves; right, zoomed on the gray circle: b) CR and c) TPS
    with the same parameters (the layout of the paper's figures 3 and 5)."""
    plt = tpplot.require_matplotlib()
    from matplotlib.patches import Circle

    fig = plt.figure(figsize=(12, 6.5))
    grid = fig.add_gridspec(2, 2, width_ratios=[2.2, 1])
    main = fig.add_subplot(grid[:, 0])
    zooms = fig.add_subplot(grid[0, 1]), fig.add_subplot(grid[1, 1])
    main.add_patch(Circle(ZOOM_CENTER, ZOOM_RADIUS, color="0.9", zorder=0))
    tpplot.plot_curve(main_cr[1], main, color=RED, label=main_cr[0], per_segment=150)
    for label, c, colour in tps:
        tpplot.plot_curve(c, main, color=colour, label=label, per_segment=150)
    if extra is not None:
        tpplot.plot_curve(extra[1], main, color=MAGENTA, label=extra[0], per_segment=150, ls="--")
    tpplot.plot_control_points(ZIGZAG, main)
    main.set_aspect("equal")
    main.set_xlim(-0.8, 17.8)
    main.set_ylim(-0.8, 7.0)
    main.legend(loc="upper left", fontsize=8)
    for ax, group, name in ((zooms[0], cr_zoom, "b) CR"), (zooms[1], tps, "c) TPS")):
        for label, c, colour in group:
            tpplot.plot_curve(c, ax, color=colour, label=label, per_segment=300)
        if name.endswith("TPS") and extra is not None:
            tpplot.plot_curve(extra[1], ax, color=MAGENTA, label=extra[0], per_segment=300, ls="--")
        tpplot.plot_control_points(ZIGZAG, ax)
        ax.set_xlim(ZOOM_CENTER[0] - ZOOM_RADIUS, ZOOM_CENTER[0] + ZOOM_RADIUS)
        ax.set_ylim(ZOOM_CENTER[1] - ZOOM_RADIUS, ZOOM_CENTER[1] + ZOOM_RADIUS)
        ax.set_aspect("equal")
        ax.set_title(f"{name}, zoomed on the gray circle", fontsize=9)
        ax.legend(loc="lower right", fontsize=7)
    fig.suptitle(title)
    fig.tight_layout()
    _finish(fig, path)


def variable_beta(points: np.ndarray) -> np.ndarray:
    """Per segment beta: 0.5 on the long segments, 1 on the short ones (shorter than half the median)."""
    length = np.linalg.norm(np.diff(points, axis=0), axis=1)
    return np.where(length < 0.5 * np.median(length), 1.0, 0.5)


def figure5(path: Path) -> list[Drawn]:
    """Centripetal CR against recursive TPS with beta = 0.5, 0.7, 1, and a per-segment beta."""
    main_cr = ("centripetal CR, beta = 0.5", CatmullRomSpline(ZIGZAG, beta=0.5), RED)
    cr_zoom = [(f"CR, beta = {b:g}", CatmullRomSpline(ZIGZAG, beta=b), col) for b, col in ((0.5, GREEN), (0.7, CYAN), (1.0, BLUE))]
    tps = [(f"TPS, beta = {b:g}", ThreePointSpline(ZIGZAG, beta=b), col) for b, col in ((0.5, GREEN), (0.7, CYAN), (1.0, BLUE))]
    betas = variable_beta(ZIGZAG)
    extra = ("TPS, variable beta (0.5 long, 1 short)", ThreePointSpline(ZIGZAG, beta=betas))
    _comparison(path, "Figure 5: centripetal CR and recursive TPS", main_cr, cr_zoom, tps, extra)
    return [Drawn("fig5", label, c) for label, c, _ in [main_cr] + tps] + [Drawn("fig5", extra[0], extra[1])]


# ---- figure 6 --------------------------------------------------------------------------------
@dataclass
class RobotRun:
    planned: Curve  # the batch curve through the waypoints
    actual: np.ndarray  # (m, 2) the path the stream produced
    retarget_at: float  # the parameter where the robot changed course
    retarget_point: np.ndarray  # P, where it was then


def robot_run(method: str, beta: float = 0.5, samples: int = 600) -> RobotRun:
    """The robot of fig. 6: it follows the stream through the waypoints, sees the obstacle halfway
    through segment RETARGET_SEGMENT, retargets through EVASION (sect. 4) and goes on."""
    cls = ThreePointSpline if method == "tps" else CatmullRomSpline
    planned = cls(WAYPOINTS, beta=beta)
    s = Stream(2, beta=beta, method=method, history=64)
    r = RETARGET_SEGMENT
    # the segment the robot is in must be final: TPS needs its end point, CR one point more
    known = r + 2 if method == "tps" else r + 3
    s.push_many(WAYPOINTS[:known])
    k = planned.knots
    at = k[r] + RETARGET_FRACTION * (k[r + 1] - k[r])
    # drive up to `at` (the clock follows), then change course there
    s.evaluate(np.linspace(0.0, at, 50))
    here = s.peek(at)
    s.retarget(EVASION, at=at)
    s.push_many(WAYPOINTS[r + 2 :])
    s.finish()
    t = np.linspace(s.domain_begin, s.ready_until, samples)
    return RobotRun(planned, s.peek(t), at, here)


def figure6(path: Path) -> list[Drawn]:
    """A course planned with centripetal CR (red) and recursive TPS (beta = 0.5, blue), changed
    during the run through an evasion point: planned dotted, driven solid."""
    plt = tpplot.require_matplotlib()
    from matplotlib.patches import Rectangle

    fig, ax = plt.subplots(figsize=(11, 5.5))
    x, y, w, h = OBSTACLE
    ax.add_patch(Rectangle((x, y), w, h, color="0.75", zorder=0, label="obstacle"))
    drawn = []
    for method, colour, name in (("catmull_rom", RED, "centripetal CR"), ("tps", BLUE, "recursive TPS, beta = 0.5")):
        run = robot_run(method)
        tpplot.plot_curve(run.planned, ax, color=colour, ls=":", lw=1.4, label=f"{name}: planned")
        ax.plot(run.actual[:, 0], run.actual[:, 1], color=colour, lw=2.0, label=f"{name}: driven")
        ax.plot(*run.retarget_point, "x", color=colour, ms=8)
        drawn.append(Drawn("fig6", f"{name} (planned)", run.planned))
    tpplot.plot_control_points(WAYPOINTS, ax, label="waypoints")
    ax.plot(*EVASION, "s", color="black", mfc="none", ms=7, label="$P_{r+1,new}$")
    ax.set_aspect("equal")
    ax.set_xlim(-0.8, 16.5)
    ax.set_ylim(-0.8, 7.5)
    ax.legend(loc="upper left", fontsize=8, ncol=2)
    ax.set_title("Figure 6: changing the next control point during an ongoing interpolation (x: where the robot saw the obstacle)",
                 fontsize=10)
    fig.tight_layout()
    _finish(fig, path)
    return drawn


FIGURES = (
    ("fig1_blending.png", figure1),
    ("fig2_alpha.png", figure2),
    ("fig3_cr_vs_tps.png", figure3),
    ("fig5_recursive.png", figure5),
    ("fig6_robot_retarget.png", figure6),
)


def all_curves() -> list[Drawn]:
    """The curves of every figure, without drawing (for the table when matplotlib is missing)."""
    out = [
        Drawn("fig1", "TPS alpha=0.5 (unit points)", ThreePointSpline(np.eye(4), alpha=0.5)),
        Drawn("fig1", "CR alpha=0.5 (unit points)", CatmullRomSpline(np.eye(4), alpha=0.5)),
    ]
    out += [Drawn("fig2", f"TPS alpha={a:g}", ThreePointSpline(FIG2_POINTS, alpha=a)) for a in (1.0, 5.0)]
    out.append(Drawn("fig3", "CR, alpha = 0.5", CatmullRomSpline(ZIGZAG, alpha=0.5)))
    out += [Drawn("fig3", f"TPS, alpha = {a:g}", ThreePointSpline(ZIGZAG, alpha=a)) for a in (0.5, 0.7, 1.0)]
    out.append(Drawn("fig5", "centripetal CR, beta = 0.5", CatmullRomSpline(ZIGZAG, beta=0.5)))
    out += [Drawn("fig5", f"TPS, beta = {b:g}", ThreePointSpline(ZIGZAG, beta=b)) for b in (0.5, 0.7, 1.0)]
    out.append(Drawn("fig5", "TPS, variable beta (0.5 long, 1 short)", ThreePointSpline(ZIGZAG, beta=variable_beta(ZIGZAG))))
    out.append(Drawn("fig6", "centripetal CR (planned)", CatmullRomSpline(WAYPOINTS, beta=0.5)))
    out.append(Drawn("fig6", "recursive TPS, beta = 0.5 (planned)", ThreePointSpline(WAYPOINTS, beta=0.5)))
    return out
