"""threepoint: Three-Point-Splines (TPS) and Catmull-Rom (CR) as cubic Hermite segments.

The C++17 core (include/threepoint/) does all the math; this package binds it with numpy arrays:

    import threepoint as tp
    c = tp.ThreePointSpline(points, beta=0.5)
    xy = c.sample(per_segment=100)

See docs/python.md for the API, the CLI (`threepoint demo`) and the figures.
"""

from ._core import InvalidInput, __version__
from .curve import CatmullRomSpline, Curve, ThreePointSpline
from .stream import Stream

__all__ = [
    "CatmullRomSpline",
    "Curve",
    "InvalidInput",
    "Stream",
    "ThreePointSpline",
    "__version__",
]
