"""The shared golden vectors (tests/vectors/*.json, written by the independent mpmath reference),
through the Python API in float64 and float32. Mirrors tests/cpp/test_vectors.cpp: a value passes
when |value - golden| <= rtol(dtype) * tol (inf-norm); at an interior knot the second derivative
may match either one-sided value (C1, not C2), judged by that segment's tolerance."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import case_ids, load_vectors, num, nums

import threepoint as tp

TPS = load_vectors("tps.json")
CR = load_vectors("catmull_rom.json")
ERRORS = load_vectors("errors.json")


def end_of(case, key):
    e = case.get(key)
    if e is None or e["kind"] == "extend":
        return "extend"
    if e["kind"] == "zero":
        return "zero"
    return nums(e["tangent"])


def build(case, dtype):
    points = nums(case["points"]).astype(dtype)
    if points.ndim == 1:
        points = points.reshape(0, 2)
    knots = case["knots"]
    param = {"uniform": "alpha", "power": "beta", "times": "times"}[knots]
    kwargs = {param: nums(case[param])}
    if case["method"] == "tps":
        return tp.ThreePointSpline(points, start=end_of(case, "start"), **kwargs)
    return tp.CatmullRomSpline(points, start=end_of(case, "start"), end=end_of(case, "end"), **kwargs)


def cases_with_dtypes(doc):
    out = []
    for c in doc["cases"]:
        for dt in ("float64", "float32"):
            if dt in c["dtypes"]:
                out.append(pytest.param(c, dt, id=f"{c['name']}-{dt}"))
    return out


def check_case(case, dtype, rtol):
    c = build(case, np.dtype(dtype))
    assert c.dtype == np.dtype(dtype)
    kv = np.array([num(k) for k in case["knot_values"]])
    got_knots = c.knots.astype(np.float64)
    assert got_knots.shape == kv.shape
    np.testing.assert_array_less(np.abs(got_knots - kv), rtol * (1 + np.abs(kv)) * len(kv) + 1e-300)

    samples = case["samples"]
    t = np.array([num(s["t"]) for s in samples]).astype(dtype)
    seg = np.array([s["segment"] for s in samples])
    tol = np.array([[num(x) for x in s["tol"]] for s in samples])
    # per segment, the largest tolerance of its samples: a knot's other one-sided second
    # derivative is judged with the tolerance of the segment it belongs to
    seg_tol = np.zeros((c.segment_count, 3))
    np.maximum.at(seg_tol, seg, tol)
    p, v, a = (x.astype(np.float64) for x in c.kinematics(t, outside="extrapolate"))
    located, _ = c.locate(t)
    for q, (name, got) in enumerate((("p", p), ("d1", v), ("d2", a))):
        want = np.array([[num(x) for x in s[name]] for s in samples])
        err = np.max(np.abs(got - want), axis=1)
        ok = err <= rtol * tol[:, q] + np.finfo(np.float64).tiny
        if name == "d2":
            for i, s in enumerate(samples):
                if not ok[i] and "d2_left" in s and case["knots"] == "power":
                    # two-valued at an interior knot (C1, not C2): a computed power-rule knot may put t
                    # on the other side; judge it by the nearest sampled segments on each side (uniform
                    # and timed knots are exact: there the assigned side must match)
                    r = seg[i]
                    other = [seg_tol[r, 2]]
                    left = [j for j in range(r - 1, -1, -1) if seg_tol[j, 2] > 0][:1]
                    right = [j for j in range(r + 1, c.segment_count) if seg_tol[j, 2] > 0][:1]
                    other_tol = max(other + [seg_tol[j, 2] for j in left + right])
                    for side in ("d2_left", "d2_right"):
                        if side in s:
                            e = np.max(np.abs(got[i] - np.array([num(x) for x in s[side]])))
                            ok[i] |= bool(e <= rtol * other_tol)
                elif s["at_knot"] and "d2_left" not in s and case["knots"] != "power":
                    assert located[i] == seg[i], f"t={t[i]} located in segment {located[i]}, reference says {seg[i]}"
        bad = np.nonzero(~ok)[0]
        assert bad.size == 0, (
            f"{name} at t={t[bad[0]]} (segment {seg[bad[0]]}, w={num(samples[bad[0]]['w'])}): "
            f"error {err[bad[0]]:.3g} > {rtol * tol[bad[0], q]:.3g}"
        )

    seg_scale = seg_tol[:, 0]
    dev, w = c.max_chord_deviation(return_w=True)
    want_dev = np.array([num(x) for x in case["chord_deviation"]])
    assert dev.shape == want_dev.shape
    np.testing.assert_array_less(np.abs(dev.astype(np.float64) - want_dev), rtol * seg_scale + 1e-300)
    if case["method"] == "tps":
        pos = want_dev > 0
        np.testing.assert_allclose(w[pos], 1 / 3, atol=1e-6)
    np.testing.assert_array_equal(c.loop_free, np.array(case["loop_free"], dtype=bool))


@pytest.mark.parametrize(("case", "dtype"), cases_with_dtypes(TPS))
def test_tps_vectors(case, dtype):
    check_case(case, dtype, TPS["tolerance"][dtype])


@pytest.mark.parametrize(("case", "dtype"), cases_with_dtypes(CR))
def test_catmull_rom_vectors(case, dtype):
    check_case(case, dtype, CR["tolerance"][dtype])


def test_vector_files_are_complete():
    assert TPS["format"] == 1 and CR["format"] == 1
    assert TPS["tolerance"]["float64"] <= 1e-12 and TPS["tolerance"]["float32"] <= 1e-5
    for doc in (TPS, CR):
        n64 = sum("float64" in c["dtypes"] for c in doc["cases"])
        n32 = sum("float32" in c["dtypes"] for c in doc["cases"])
        assert n64 > 20 and n32 > 10


def error_points(case):
    pts = case["points"]
    if not pts:
        return np.zeros((0, 2))
    if len({len(p) for p in pts}) > 1:
        return [[num(x) for x in p] for p in pts]  # ragged: the Python layer rejects it
    return nums(pts)


@pytest.mark.parametrize("case", ERRORS["cases"], ids=case_ids(ERRORS["cases"]))
def test_error_vectors(case):
    expected = case["error"]
    with pytest.raises(ValueError) as info:
        case = dict(case, points=error_points(case))
        knots = case["knots"]
        param = {"uniform": "alpha", "power": "beta", "times": "times"}[knots]
        kwargs = {param: nums(case[param]) if isinstance(case[param], list) else num(case[param])}
        cls = tp.ThreePointSpline if case["method"] == "tps" else tp.CatmullRomSpline
        extra = {"end": end_of(case, "end")} if cls is tp.CatmullRomSpline else {}
        cls(case["points"], start=end_of(case, "start"), **kwargs, **extra)
    err = info.value
    if isinstance(err, tp.InvalidInput):
        assert err.status == expected, str(err)
        assert str(err).startswith("threepoint:")
    else:  # a shape problem caught before the core: a plain ValueError naming the argument
        assert expected == "size_mismatch", f"{case['name']}: {err}"
        assert any(name in str(err) for name in ("points", "start", "end")), str(err)
