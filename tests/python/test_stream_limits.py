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
