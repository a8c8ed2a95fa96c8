"""The streaming API: it equals the batch curve where no retarget happened, and a retarget keeps C1."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from strategies import configs, horner_end

import threepoint as tp


def stream_of(cfg, **kw) -> tp.Stream:
    opts = {"uniform": {"alpha": cfg.value}, "power": {"beta": cfg.value}, "times": {"times": True}}[cfg.rule]
    s = tp.Stream(cfg.points.shape[1], method=cfg.method, history=64, **opts, **kw)
    s.push_many(cfg.points, cfg.value if cfg.rule == "times" else None)
    return s


def scale_of(points):
    return float(np.max(np.abs(points))) + 1.0


@given(configs(per_segment=False))
def test_stream_equals_batch(cfg):
    c = cfg.build()
    s = stream_of(cfg)
    k = c.knots
    # TPS: every segment is final once its end point is in; CR: all but the last (one point latency)
    final = c.segment_count - (0 if cfg.method == "tps" else 1)
    assert s.ready_until == pytest.approx(k[final], rel=1e-12, abs=1e-12)
    assert s.latency_points == (0 if cfg.method == "tps" else 1)
    u = np.linspace(0, 1, 9)
    t = (k[:final, None] + u * np.diff(k)[:final, None]).ravel()
    if t.size:
        for d in (0, 1, 2):
            if d == 2:  # two-valued at the knots: compare inside the segments only
                t = (k[:final, None] + u[1:-1] * np.diff(k)[:final, None]).ravel()
            want = c.evaluate(t, d)
            np.testing.assert_allclose(s.peek(t, d), want, rtol=1e-9, atol=1e-9 * (np.max(np.abs(want)) + 1))


@given(configs(methods=("catmull_rom",), per_segment=False))
def test_finished_cr_stream_equals_batch_with_extend_end(cfg):
    c = cfg.build()
    s = stream_of(cfg)
    s.finish()
    assert s.ready_until == pytest.approx(c.knots[-1], rel=1e-12, abs=1e-12)
    t = np.linspace(c.knots[0], c.knots[-1], 50)
    np.testing.assert_allclose(s.peek(t), c.evaluate(t), rtol=1e-9, atol=1e-9 * scale_of(cfg.points))


def test_finish_uses_the_end_condition_and_pushes_continue():
    pts = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 3.0], [4.0, 0.0]])
    for end in ("zero", [1.0, -1.0]):
        c = tp.CatmullRomSpline(pts, beta=0.5, end=end)
        s = tp.Stream(2, beta=0.5, method="catmull_rom", end=end)
        s.push_many(pts)
        s.finish()
        t = np.linspace(0, c.knots[-1], 40)
        np.testing.assert_allclose(s.peek(t), c.evaluate(t), atol=1e-12)
        np.testing.assert_allclose(s.peek(c.knots[-1], 1), c.tangents[-1], atol=1e-12)
    s.push([6.0, 1.0])  # the stream goes on after finish()
    assert s.pushed == 5


@given(configs(rules=("uniform", "power"), min_points=3, dims=(2, 3), per_segment=False),
       st.floats(0.05, 0.95), st.lists(st.floats(-50, 50), min_size=3, max_size=3))
def test_retarget_keeps_c1(cfg, frac, target):
    s = stream_of(cfg)
    if s.segments == 0:
        return
    t0, h, _ = s.segment_data()
    at = float(t0[-1] + frac * h[-1])  # inside the newest final segment
    s.evaluate(np.linspace(t0[-1], at, 5))  # the clock reaches `at`
    before_p, before_v, _ = s.kinematics(at, advance=False)
    p_new = np.array(target[: cfg.points.shape[1]])
    s.retarget(p_new, at=at)
    t0, h, coef = s.segment_data()
    if cfg.method == "tps":
        i = int(np.nonzero(np.isclose(t0, at, rtol=0, atol=1e-12 * (abs(at) + 1)))[0][-1])
        np.testing.assert_allclose(coef[i, 0], before_p, rtol=1e-12, atol=1e-12 * scale_of(cfg.points))
        np.testing.assert_allclose(coef[i, 1] / h[i], before_v, rtol=1e-9, atol=1e-9 * (np.max(np.abs(before_v)) + 1))
        end_p, _ = horner_end(coef[i : i + 1])
        np.testing.assert_allclose(end_p[0], p_new, rtol=0, atol=1e-9 * scale_of(cfg.points))
    # either way the output through `at` is C1: the trimmed segment ends there with the same state
    end_p, end_dw = horner_end(coef)
    j = int(np.argmin(np.abs(t0 + h - at)))
    np.testing.assert_allclose(end_p[j], before_p, rtol=0, atol=1e-9 * scale_of(cfg.points))
    np.testing.assert_allclose(end_dw[j] / h[j], before_v, rtol=1e-7, atol=1e-7 * (np.max(np.abs(before_v)) + 1))
    # and pushing on continues C1 through the new point
    s.push(cfg.points[-1] + 1.0)
    s.push(cfg.points[-1] - 2.0)
    t0, h, coef = s.segment_data()
    end_p, end_dw = horner_end(coef)
    live = h > 0
    t0, h, coef, end_p, end_dw = t0[live], h[live], coef[live], end_p[live], end_dw[live]
    vscale = np.max(np.abs(coef[:, 1] / h[:, None])) + 1
    np.testing.assert_allclose(end_p[:-1], coef[1:, 0], rtol=0, atol=1e-9 * (scale_of(cfg.points) + 60))
    np.testing.assert_allclose(end_dw[:-1] / h[:-1, None], coef[1:, 1] / h[1:, None], rtol=1e-7, atol=1e-7 * vscale)


def test_stream_outputs_as_soon_as_known():
    s = tp.Stream(2, beta=0.5)
    assert not s.ready
    with pytest.raises(tp.InvalidInput, match="no point yet") as e:
        s.evaluate(0.0)
    assert e.value.status == "not_ready"
    s.push([0.0, 0.0])
    s.push([3.0, 4.0])
    assert s.ready_until == pytest.approx(5.0**0.5)
    np.testing.assert_allclose(s.evaluate(s.ready_until), [3.0, 4.0])
    cr = tp.Stream(2, beta=0.5, method="catmull_rom")
    cr.push([0.0, 0.0])
    cr.push([3.0, 4.0])
    assert cr.ready_until == 0.0 and cr.lag == pytest.approx(5.0**0.5)


def test_timed_stream_and_clock():
    s = tp.Stream(1, times=True)
    assert s.timed
    s.push([0.0], time=10.0)
    s.push([1.0], time=11.0)
    s.push([3.0], time=12.0)
    np.testing.assert_allclose(s.evaluate([11.0, 12.0]), [[1.0], [3.0]])
    assert s.clock == 12.0
    s.peek(11.5)
    assert s.clock == 12.0
    # past ready_until the C1 tail decelerates and holds (docs/streaming.md)
    p_far = s.peek(100.0)
    assert np.all(np.isfinite(p_far))


def test_float32_stream():
    s = tp.Stream(3, dtype=np.float32, beta=0.5)
    s.push_many(np.array([[0, 0, 0], [1, 2, 2], [4, 2, 0]], dtype=np.float32))
    out = s.evaluate(np.linspace(0, s.ready_until, 5))
    assert out.dtype == np.float32 and out.shape == (5, 3)
