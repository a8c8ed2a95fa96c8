"""Properties of the batch curves (hypothesis): interpolation, C1 joins, affine / similarity
invariance, derivatives against finite differences, and the chord-deviation maximum."""

from __future__ import annotations

import numpy as np
from hypothesis import given
from hypothesis import strategies as st
from strategies import configs, horner_end, random_rotation


def scale_of(points: np.ndarray) -> float:
    return float(np.max(np.abs(points))) + 1.0


@given(configs())
def test_interpolates_every_knot(cfg):
    c = cfg.build()
    np.testing.assert_allclose(c.evaluate(c.knots), cfg.points, rtol=0, atol=1e-12 * scale_of(cfg.points) * 10)
    s = c.sample(7)
    np.testing.assert_allclose(s[::7], cfg.points, rtol=0, atol=1e-12 * scale_of(cfg.points) * 10)


@given(configs(min_points=3))
def test_joins_are_c1(cfg):
    c = cfg.build()
    coef, k = c.coefficients, c.knots
    h = np.diff(k)
    end_p, end_dw = horner_end(coef)
    left_v = end_dw[:-1] / h[:-1, None]  # dF/dt at the end of segment r-1
    right_v = coef[1:, 1] / h[1:, None]  # dF/dt at the start of segment r
    vscale = np.max(np.abs(c.tangents)) + 1.0
    np.testing.assert_allclose(end_p[:-1], coef[1:, 0], rtol=0, atol=1e-11 * scale_of(cfg.points))
    np.testing.assert_allclose(left_v, right_v, rtol=0, atol=1e-9 * vscale)
    # and the API's velocity at the knots is that one value
    np.testing.assert_allclose(c.evaluate(k[1:-1], derivative=1), right_v, rtol=0, atol=1e-9 * vscale)


@given(configs(rules=("uniform", "times")), st.integers(0, 2**32 - 1))
def test_affine_invariance_uniform_and_timed(cfg, seed):
    rng = np.random.default_rng(seed)
    dim = cfg.points.shape[1]
    a = random_rotation(rng, dim) @ np.diag(rng.uniform(0.5, 2.0, dim)) @ random_rotation(rng, dim)  # a shear
    b = rng.uniform(-10, 10, dim)
    c1, c2 = cfg.build(), cfg.build(cfg.points @ a.T + b)
    np.testing.assert_allclose(c2.knots, c1.knots, rtol=1e-14, atol=1e-14)
    np.testing.assert_allclose(c2.sample(9), c1.sample(9) @ a.T + b, rtol=0, atol=1e-10 * scale_of(cfg.points) * 4)


# one beta for all segments: with per-segment betas the ratios h_r / h_{r-1} change under scaling
@given(configs(rules=("power",), per_segment=False), st.integers(0, 2**32 - 1), st.floats(0.5, 2.0))
def test_similarity_invariance_recursive(cfg, seed, lam):
    rng = np.random.default_rng(seed)
    dim = cfg.points.shape[1]
    r = random_rotation(rng, dim)
    b = rng.uniform(-10, 10, dim)
    c1, c2 = cfg.build(), cfg.build(lam * cfg.points @ r.T + b)
    beta = np.broadcast_to(np.asarray(cfg.value, dtype=float), (cfg.points.shape[0] - 1,))
    # the knot intervals scale by lam^beta (ERRATA B7), the curve maps point for point
    np.testing.assert_allclose(np.diff(c2.knots), np.diff(c1.knots) * lam**beta, rtol=1e-12)
    np.testing.assert_allclose(c2.sample(9), lam * c1.sample(9) @ r.T + b, rtol=0, atol=1e-10 * scale_of(cfg.points) * 4)


@given(configs(), st.floats(0.1, 0.9))
def test_derivatives_match_finite_differences(cfg, w):
    c = cfg.build()
    k = c.knots
    t = k[:-1] + w * np.diff(k)
    eps = 1e-5 * np.diff(k)
    p, v, a = c.kinematics(t)
    fd1 = (c.evaluate(t + eps) - c.evaluate(t - eps)) / (2 * eps[:, None])
    fd2 = (c.evaluate(t + eps, 1) - c.evaluate(t - eps, 1)) / (2 * eps[:, None])
    np.testing.assert_allclose(fd1, v, rtol=1e-6, atol=1e-6 * (np.max(np.abs(v)) + 1))
    np.testing.assert_allclose(fd2, a, rtol=1e-6, atol=1e-6 * (np.max(np.abs(a)) + 1))


def distance_to_line(x: np.ndarray, p0: np.ndarray, p1: np.ndarray) -> np.ndarray:
    d = p1 - p0
    r = x - p0
    perp = r - (np.sum(r * d, axis=-1) / np.dot(d, d))[..., None] * d
    return np.linalg.norm(perp, axis=-1)


@given(configs(methods=("tps",), dims=(2, 3)))
def test_tps_chord_deviation_is_maximal_at_one_third(cfg):
    c = cfg.build()
    d, w = c.max_chord_deviation(return_w=True)
    k, p = c.knots, cfg.points
    u = np.linspace(0, 1, 601)
    for r in range(c.segment_count):
        t = k[r] + u * (k[r + 1] - k[r])
        dist = distance_to_line(c.evaluate(t, outside="clamp"), p[r], p[r + 1])
        scale = np.linalg.norm(p[r + 1] - p[r]) + np.max(np.abs(c.tangents)) * (k[r + 1] - k[r]) + 1e-300
        assert np.argmax(dist) == 200 or np.max(dist) <= 1e-9 * scale  # u = 1/3 on the grid
        np.testing.assert_allclose(d[r], np.max(dist), rtol=1e-9, atol=1e-12 * scale)
        if d[r] > 0:
            assert abs(w[r] - 1 / 3) < 1e-12


@given(configs(methods=("catmull_rom",), dims=(2, 3)))
def test_cr_chord_deviation_is_the_exact_maximum(cfg):
    c = cfg.build()
    d, w = c.max_chord_deviation(return_w=True)
    k, p = c.knots, cfg.points
    u = np.linspace(0, 1, 2001)
    for r in range(c.segment_count):
        t = k[r] + u * (k[r + 1] - k[r])
        dist = distance_to_line(c.evaluate(t, outside="clamp"), p[r], p[r + 1])
        scale = np.linalg.norm(p[r + 1] - p[r]) + 1e-300
        assert d[r] >= np.max(dist) - 1e-10 * scale  # an upper bound of every sample...
        assert d[r] <= np.max(dist) * (1 + 1e-5) + 1e-10 * scale  # ...and attained
        tr = k[r] + w[r] * (k[r + 1] - k[r])
        np.testing.assert_allclose(distance_to_line(c.evaluate(tr, outside="clamp"), p[r], p[r + 1]), d[r],
                                   rtol=1e-8, atol=1e-10 * scale)


@given(configs(dims=(2, 3)))
def test_chord_distance_agrees_with_geometry(cfg):
    c = cfg.build()
    k, p = c.knots, cfg.points
    t = k[:-1] + 0.37 * np.diff(k)
    want = np.array([distance_to_line(c.evaluate(t[r]), p[r], p[r + 1]) for r in range(c.segment_count)])
    np.testing.assert_allclose(c.chord_distance(t), want, rtol=1e-9, atol=1e-12 * scale_of(p))


@given(configs(), st.sampled_from([np.float32]))
def test_float32_follows_float64(cfg, dt):
    c64, c32 = cfg.build(), cfg.build(dtype=dt)
    assert c32.dtype == np.float32 and c32.knots.dtype == np.float32
    s64, s32 = c64.sample(5), c32.sample(5)
    assert s32.dtype == np.float32
    # float32 knots drift with the rounding of the power rule; compare by local parameter (sample)
    scale = np.max(np.abs(s64)) + np.max(np.abs(c64.tangents)) * np.max(np.diff(c64.knots)) + 1.0
    np.testing.assert_allclose(s32, s64, rtol=0, atol=2e-4 * scale)
