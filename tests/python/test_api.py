"""The shape of the API: arrays in and out, dtypes, the version, the stubs."""

from __future__ import annotations

import ast
import importlib.metadata
import re
from pathlib import Path

import numpy as np
import pytest
from conftest import ROOT

import threepoint as tp
from threepoint import _core

P = np.array([[0.0, 0.0, 1.0], [1.0, 2.0, 0.0], [3.0, 3.0, 2.0], [4.0, 0.0, 1.0], [6.0, 1.0, 0.0]])


def test_one_version_source():
    header = (ROOT / "include" / "threepoint" / "version.hpp").read_text()
    want = re.search(r'#define THREEPOINT_VERSION_STRING "([^"]+)"', header).group(1)
    assert tp.__version__ == want
    assert importlib.metadata.version("threepoint") == want


def test_package_is_typed():
    pkg = Path(tp.__file__).parent
    assert (pkg / "py.typed").exists()
    assert (pkg / "_core.pyi").exists()


def test_stub_lists_what_the_module_has():
    stub = ast.parse((Path(tp.__file__).parent / "_core.pyi").read_text())
    classes = {n.name: n for n in stub.body if isinstance(n, ast.ClassDef)}
    for name in ("Curve", "Stream"):
        members = {m.name for m in classes[name].body if isinstance(m, ast.FunctionDef)}
        real = {m for m in dir(getattr(_core, name)) if not m.startswith("_")} | {"__init__"}
        assert members == real, f"{name}: stub {sorted(members ^ real)} differ"
    assert "InvalidInput" in classes


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_dtype_in_is_dtype_out(dtype):
    c = tp.ThreePointSpline(P.astype(dtype), beta=0.5)
    assert c.dtype == dtype
    for a in (c.knots, c.evaluate(1.0), c.sample(3), c.max_chord_deviation(), c.tangents, c.coefficients):
        assert a.dtype == dtype
    assert c.loop_free.dtype == np.bool_


def test_integer_and_list_input_become_float64():
    c = tp.CatmullRomSpline([[0, 0], [1, 2], [3, 3]])
    assert c.dtype == np.float64
    np.testing.assert_array_equal(c.points, [[0, 0], [1, 2], [3, 3]])


def test_non_contiguous_input_is_accepted():
    big = np.zeros((10, 6))
    big[::2, ::2] = P
    view = big[::2, ::2]
    assert not view.flags.c_contiguous
    c1, c2 = tp.ThreePointSpline(view, alpha=0.7), tp.ThreePointSpline(np.ascontiguousarray(view), alpha=0.7)
    np.testing.assert_array_equal(c1.sample(5), c2.sample(5))
    t = np.linspace(0, 4, 20)[::3]
    np.testing.assert_array_equal(c1.evaluate(t), c2.evaluate(np.ascontiguousarray(t)))
    fortran = np.asfortranarray(P)
    np.testing.assert_array_equal(tp.ThreePointSpline(fortran).sample(4), tp.ThreePointSpline(P).sample(4))


def test_evaluate_shapes():
    c = tp.ThreePointSpline(P)
    assert c.evaluate(1.5).shape == (3,)
    assert c(np.array([0.5, 1.5])).shape == (2, 3)
    assert c.evaluate(np.ones((4, 5)), derivative=2).shape == (4, 5, 3)
    p, v, a = c.kinematics([0.5, 1.5])
    np.testing.assert_array_equal(p, c.evaluate([0.5, 1.5]))
    np.testing.assert_array_equal(v, c.evaluate([0.5, 1.5], 1))
    np.testing.assert_array_equal(a, c.evaluate([0.5, 1.5], 2))
    seg, w = c.locate([0.0, 0.5, 1.0, 4.0])
    np.testing.assert_array_equal(seg, [0, 0, 1, 3])  # right-continuous; the end in the last segment
    np.testing.assert_allclose(w, [0, 0.5, 0, 1])


def test_sample_layout():
    c = tp.ThreePointSpline(P, beta=0.5)
    s = c.sample(per_segment=4)
    assert s.shape == (c.segment_count * 4 + 1, 3)
    t, s2 = c.sample(4, return_t=True)
    np.testing.assert_array_equal(s, s2)
    np.testing.assert_allclose(s, c.evaluate(t), rtol=0, atol=1e-12)
    np.testing.assert_allclose(t[::4], c.knots)
    np.testing.assert_allclose(c.sample(4, derivative=1)[1:-1], c.evaluate(t[1:-1], 1), atol=1e-12)


def test_segment_r_spans_its_knots():
    c = tp.CatmullRomSpline(P, times=[0.0, 0.5, 2.0, 2.5, 4.0])
    np.testing.assert_array_equal(c.knots, [0.0, 0.5, 2.0, 2.5, 4.0])
    assert c.domain == (0.0, 4.0)
    np.testing.assert_array_equal(c.evaluate(c.knots), P)


def test_end_conditions_follow_the_core():
    m0, m1 = np.array([1.0, 0.0, 0.0]), np.array([0.0, -2.0, 0.0])
    c = tp.CatmullRomSpline(P, beta=0.5, start=m0, end=m1)
    np.testing.assert_allclose(c.tangents[0], m0)  # used as given, per unit of the parameter
    np.testing.assert_allclose(c.tangents[-1], m1, atol=1e-12)
    z = tp.ThreePointSpline(P, start="zero")
    np.testing.assert_allclose(z.tangents[0], 0)
    e = tp.ThreePointSpline(P, alpha=0.5)  # extend: segment 0 is the chord, m_0 = alpha q_0
    np.testing.assert_allclose(e.tangents[0], 0.5 * (P[1] - P[0]))


def test_per_segment_alpha_and_beta():
    c = tp.ThreePointSpline(P, beta=[0.5, 1.0, 0.5, 1.0])
    np.testing.assert_allclose(np.diff(c.knots), np.linalg.norm(np.diff(P, axis=0), axis=1) ** [0.5, 1.0, 0.5, 1.0])
    u = tp.ThreePointSpline(P, alpha=[0.5, 1.0, 0.5, 1.0])
    assert u.parameter_values.tolist() == [0.5, 1.0, 0.5, 1.0]
    # the alpha of segment j scales the tangent that starts segment j + 1 (eq. 2, ERRATA C)
    np.testing.assert_allclose(u.tangents[2], 1.0 * (P[2] - P[1]))


def test_repr_and_properties():
    c = tp.ThreePointSpline(P, beta=0.5)
    assert repr(c).startswith("ThreePointSpline(5 points, dim=3, beta=0.5, dtype=float64")
    assert c.method == "tps" and c.knot_rule == "power" and c.dim == 3 and c.segment_count == 4
    assert tp.CatmullRomSpline(P).method == "catmull_rom"
    with pytest.raises(ValueError):
        c.points[0, 0] = 1.0  # read-only
    s = tp.Stream(3, beta=0.5, method="cr")
    assert s.method == "catmull_rom" and "Stream(dim=3" in repr(s)


def test_default_alphas():
    # TPS default alpha 1 (eq. 2), CR default alpha 0.5 (the classic Catmull-Rom, eq. 3)
    np.testing.assert_allclose(tp.ThreePointSpline(P).tangents[2], P[2] - P[1])
    np.testing.assert_allclose(tp.CatmullRomSpline(P).tangents[2], 0.5 * (P[3] - P[1]))


@pytest.mark.parametrize("make", [
    lambda P: tp.ThreePointSpline(P, beta=0.5, start=[1.0, -1.0]),
    lambda P: tp.ThreePointSpline(P.astype(np.float32), alpha=[0.5, 1.0, 1.5, 2.0]),
    lambda P: tp.CatmullRomSpline(P, times=[0.0, 1.0, 3.0, 4.0, 7.0], start="zero", end=[2.0, 0.5]),
    lambda P: tp.CatmullRomSpline(P),
])
def test_pickle_and_deepcopy_rebuild_the_same_curve(make):
    import copy
    import pickle

    P = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 3.0], [4.0, 1.0], [6.0, 2.0]])
    c = make(P)
    assert copy.copy(c) is c  # immutable
    for d in (pickle.loads(pickle.dumps(c)), copy.deepcopy(c)):
        assert type(d) is type(c) and d.dtype == c.dtype and repr(d) == repr(c)
        np.testing.assert_array_equal(d.knots, c.knots)
        np.testing.assert_array_equal(d.coefficients, c.coefficients)
        np.testing.assert_array_equal(d.parameter_values, c.parameter_values)


def test_a_curve_keeps_its_own_copy_of_the_values():
    P = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 3.0], [4.0, 1.0]])
    t = np.array([0.0, 1.0, 2.5, 4.0])
    alpha = np.array([0.5, 1.0, 2.0])
    c, u = tp.CatmullRomSpline(P, times=t), tp.ThreePointSpline(P, alpha=alpha)
    before = repr(c), repr(u)
    t[:] = 9.0
    alpha[:] = 7.0
    np.testing.assert_array_equal(c.parameter_values, [0.0, 1.0, 2.5, 4.0])
    np.testing.assert_array_equal(u.parameter_values, [0.5, 1.0, 2.0])
    assert (repr(c), repr(u)) == before
