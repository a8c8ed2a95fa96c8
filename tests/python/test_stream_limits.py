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


def test_a_rejected_evaluation_leaves_the_clock_where_it_was():
    s = tp.Stream(2)
    s.push_many(np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]]))
    s.evaluate(1.2)
    for call in (lambda: s.evaluate([1.9, np.nan]), lambda: s.kinematics([1.8, np.inf]),
                 lambda: s.evaluate([1.7, np.nan], derivative=1)):
        with pytest.raises(tp.InvalidInput, match="is not finite"):
            call()
        assert s.clock == 1.2
    s.retarget([5.0, 5.0], at=1.5)  # still allowed: the clock did not pass 1.5
    assert s.evaluate([1.6, 1.55]).shape == (2, 2) and s.clock == 1.6  # the latest t, not the last one


def test_a_retarget_time_is_the_previous_time_of_the_next_push():
    s = tp.Stream(2, times=True)
    s.push([0.0, 0.0], time=0.0)
    s.push([1.0, 1.0], time=1.0)
    s.retarget([5.0, 5.0], at=0.5, time=3.0)
    with pytest.raises(tp.InvalidInput, match=r"time=2 must be later than the previous time 3 "):
        s.push([2.0, 2.0], time=2.0)
    s.reset()
    s.push([0.0, 0.0], time=-4.0)
    with pytest.raises(tp.InvalidInput, match=r"time=-5 must be later than the previous time -4 "):
        s.push([2.0, 2.0], time=-5.0)


@pytest.mark.parametrize("method", ["tps", "catmull_rom"])
def test_the_tail_scales_with_the_knots(method):
    # t -> S t with the points unchanged is the same motion in slower time: positions equal at the
    # same fraction of the horizon, for every S (tau^2 would overflow at S = 1e200)
    pts = np.array([[0.0], [1.0], [3.0]])
    f = np.array([0.0, 0.25, 0.5, 0.75, 0.999, 1.0, 2.0])
    ref = None
    for scale in (1.0, 1e100, 1e200, 1e300):
        s = tp.Stream(1, method=method, time_scale=scale)
        s.push_many(pts)
        h = scale  # uniform knots: every segment, and so the horizon, lasts time_scale
        p = s.peek(s.ready_until + f * h)
        assert np.all(np.isfinite(p))
        if ref is None:
            ref = p
        np.testing.assert_allclose(p, ref, rtol=1e-14, atol=0)


def test_a_copied_stream_is_independent():
    import copy
    import pickle

    s = tp.Stream(2, beta=0.5)
    s.push_many(np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 3.0]]))
    s.evaluate(0.5)
    for c in (s.copy(), copy.copy(s), copy.deepcopy(s)):
        t = np.linspace(0, s.ready_until + 1, 9)
        np.testing.assert_array_equal(c.peek(t), s.peek(t))
        assert (c.clock, c.pushed, c.ready_until) == (s.clock, s.pushed, s.ready_until)
        c.push([4.0, 1.0])
        c.reset()
        assert s.pushed == 3 and c.pushed == 0
    with pytest.raises(TypeError, match="a Stream cannot be pickled"):
        pickle.dumps(s)


def test_a_knot_that_would_overflow_is_refused_and_nothing_is_lost():
    s = tp.Stream(1, time_scale=1e308)
    s.push([0.0])
    s.push([1.0])
    before = (s.pushed, s.ready_until, s.peek([0.0, 5e307, 1e308]).tolist())
    with pytest.raises(tp.InvalidInput, match="overflow") as e:
        s.push([2.0])  # its segment would end at 2e308
    assert e.value.status == "bad_parameter"
    assert (s.pushed, s.ready_until, s.peek([0.0, 5e307, 1e308]).tolist()) == before
