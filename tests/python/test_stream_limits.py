"""The stream's limits through Python: nothing accepted is lost, nothing overflows silently."""
import numpy as np
import pytest

import threepoint as tp


def test_history_full_refuses_and_keeps_the_state():
    s = tp.Stream(dim=1, history=8)
    for i in range(9):
        s.push([float(i)])
    before = s.peek(np.linspace(0, 8, 17))  # peek leaves the clock alone
    with pytest.raises(tp.InvalidInput, match="history=") as e:
        s.push([9.0])
    assert e.value.status == "history_full"
    np.testing.assert_array_equal(s.peek(np.linspace(0, 8, 17)), before)
    s.evaluate(8.0)  # the clock passes the old segments
    s.push([9.0])
    assert s.ready_until == pytest.approx(9.0)


def test_a_segment_that_would_overflow_is_refused():
    s = tp.Stream(dim=1)
    s.push([0.0])
    with pytest.raises(tp.InvalidInput, match="overflow") as e:
        s.push([7e307])
    assert e.value.status == "bad_parameter"
    s.push([1.0])
    assert np.all(np.isfinite(s.evaluate(np.linspace(0, 3, 13), derivative=2)))


def test_catmull_rom_defaults_to_the_classic_alpha():
    pts = np.array([[0.0], [1.0], [3.0], [4.0]])
    c = tp.CatmullRomSpline(pts)
    ref = tp.CatmullRomSpline(pts, alpha=0.5)
    t = np.linspace(0, 3, 31)
    np.testing.assert_array_equal(c(t), ref(t))


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_sample_into_a_callers_array(dtype):
    pts = np.array([[0, 0], [1, 2], [3, 3], [4, 1], [6, 2]], dtype=dtype)
    c = tp.ThreePointSpline(pts, beta=0.5)
    want = c.sample(10, derivative=1)
    out = np.full_like(want, np.nan)
    assert c.sample(10, derivative=1, out=out) is out
    np.testing.assert_array_equal(out, want)
    with pytest.raises(ValueError, match=r"out: must have shape \(41, 2\)"):
        c.sample(10, out=np.empty((40, 2), dtype=dtype))
    with pytest.raises(TypeError, match="out: must be a float"):
        c.sample(10, out=np.empty((41, 2), dtype=np.float16))
    with pytest.raises(ValueError, match="C-contiguous"):
        c.sample(10, out=np.empty((2, 41), dtype=dtype).T)
    ro = np.empty((41, 2), dtype=dtype)
    ro.flags.writeable = False
    with pytest.raises(ValueError, match="writeable"):
        c.sample(10, out=ro)


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_sample_on_several_threads_is_the_same(dtype):
    # 6,000 segments x 100 x 3 values: 14 MB in float64; float32 twice the points (the same bytes),
    # so that the default splits both across the cores
    n = 6001 if dtype == np.float64 else 12001
    pts = np.random.default_rng(7).uniform(-100, 100, (n, 3)).astype(dtype)
    pts[300] = pts[301]  # a skipped segment
    c = tp.CatmullRomSpline(pts, beta=0.5)
    one = c.sample(100, workers=1)
    if dtype == np.float64:  # (in float32, t near 2e4 is itself rounded by 1e-3)
        t = c.sample(100, return_t=True, workers=1)[0]
        np.testing.assert_allclose(one[::997], c(t[::997]), rtol=0, atol=1e-9)
    for workers in (None, 2, 3, 8):
        np.testing.assert_array_equal(c.sample(100, workers=workers), one)
        out = np.full_like(one, np.nan)
        assert c.sample(100, out=out, workers=workers) is out
        np.testing.assert_array_equal(out, one)
    np.testing.assert_array_equal(c.sample(100, derivative=2, workers=3), c.sample(100, derivative=2, workers=1))


def test_workers_is_checked():
    c = tp.ThreePointSpline(np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 3.0]]))
    for bad in (0, -1, 257):
        with pytest.raises(ValueError, match=r"workers: must be None or an integer from 1 to 256, got"):
            c.sample(10, workers=bad)
    with pytest.raises(TypeError, match="workers: must be an integer"):
        c.sample(10, workers=1.5)
