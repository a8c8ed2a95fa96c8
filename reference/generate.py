#!/usr/bin/env python3
"""Write the golden vectors tests/vectors/{tps,catmull_rom,errors}.json from the mpmath reference.

    python reference/generate.py [--out DIR]      (default DIR: tests/vectors under the repo root)

Only the standard library and mpmath are used. The output is byte-for-byte deterministic: every case has
its own random.Random(seed) (seed = CRC-32 of the case name), keys are sorted, floats are the nearest double
of the 50-digit value, written with Python's repr. Self-checks assert and stop the run on any failure.
"""

import argparse
import json
import os
import random
import struct
import sys
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.dont_write_bytecode = True   # keep reference/ free of __pycache__

from mpmath import mp, mpf  # noqa: E402

import threepoint_ref as ref  # noqa: E402

W_SAMPLES = [mpf(1) / 10, mpf(1) / 3, mpf(1) / 2, mpf(77) / 100, mpf(999) / 1000]
EPS_CHECK = mpf(10) ** -40
TOLERANCE = {
    "float64": 1e-12,
    "float32": 1e-5,
    "provenance": (
        "Each sample's 'tol' = [pos, d1, d2] is an absolute error per unit of relative tolerance; a test "
        "passes when |value - golden| <= rtol(dtype) * tol componentwise (inf-norm), with rtol 1e-12 for "
        "float64 and 1e-5 for float32. For the sample's segment r (h = h_r, m0 = m_r, m1 = m_{r+1}, "
        "D = P_{r+1} - P_r, inf-norms): S = max(|P_r|, |P_{r+1}|, |D|, h|m0|, h|m1|), "
        "Sd = max(|D|, h|m0|, h|m1|), K = max(|k_r|, |k_{r+1}|)/h for the power rule (computed knots carry "
        "rounding that a local parameter w = (t - k_r)/h amplifies by K) and 0 for uniform and times; "
        "tol = [S(1+K), Sd/h (1+K), Sd/h^2 (1+K)]. These are the magnitudes of the Hermite terms of the "
        "segment and of their first and second parameter derivatives, so rtol is a few hundred ulps of the "
        "largest term. For a curve whose points all coincide: tol = [max|P|, 0, 0], d1 = d2 = 0."
    ),
}


# ---------------------------------------------------------------------------------------------------
# random inputs, all exactly representable in float32 unless the case is float64-only
# ---------------------------------------------------------------------------------------------------

def r_coord(rng, lim=102400):
    return rng.randint(-lim, lim) / 1024.0           # multiples of 1/1024 in [-100, 100]


def r_points(rng, n, dim):
    return [[r_coord(rng) for _ in range(dim)] for _ in range(n)]


def r_times(rng, n, t0=None):
    t = rng.randint(-1024, 1024) / 256.0 if t0 is None else t0
    out = [t]
    for _ in range(n - 1):
        t += rng.randint(32, 768) / 256.0            # steps of 1/8 .. 3 in multiples of 1/256
        out.append(t)
    return out


def r_tangent(rng, dim):
    return [r_coord(rng, 51200) for _ in range(dim)]


def f32(x):
    """x rounded to float32 (as a double), so that float32 and float64 tests see the same exact input;
    used for the non-dyadic parameters 0.7 and 0.3 (the names keep the nominal value)."""
    return struct.unpack("<f", struct.pack("<f", x))[0]


def seed_of(name):
    return zlib.crc32(name.encode("utf-8"))


# ---------------------------------------------------------------------------------------------------
# one golden case
# ---------------------------------------------------------------------------------------------------

def fnum(x):
    return ref.to_double(x)


def fvec(v, scale=None):
    """doubles; with a scale, 50-digit rounding noise (|x| <= 1e-40 scale) is written as an exact 0"""
    if scale is not None:
        v = [mpf(0) if abs(x) <= EPS_CHECK * scale else x for x in v]
    return [fnum(x) for x in v]


def rel_close(a, b, scale, eps=EPS_CHECK):
    return all(abs(x - y) <= eps * scale for x, y in zip(a, b))


def build_inputs(name, method, rule, param, points, start=None, end=None, dtypes=("float32", "float64")):
    case = {"name": name, "method": method, "knots": rule, "dim": len(points[0]),
            "dtypes": list(dtypes), "points": points,
            "start": start or {"kind": "extend"}}
    if method == "catmull_rom":
        case["end"] = end or {"kind": "extend"}
    if rule == "uniform":
        case["alpha"] = param
    elif rule == "power":
        case["beta"] = param
    else:
        case["times"] = param
    return case


def check_curve(sp, name):
    """Self-checks that do not depend on the samples."""
    n = sp.n
    # interpolation at every knot, from each live segment and from the contract evaluation
    for r in sp.live:
        S = sp.seg_scale(r)[0]
        p0 = sp.eval_segment(r, sp.k[r])[0]
        p1 = sp.eval_segment(r, sp.k[r + 1])[0]
        assert rel_close(p0, sp.P[r], S) and rel_close(p1, sp.P[r + 1], S), (name, "interpolation", r)
    for j in range(n):
        _, p, _, _ = sp.evaluate(sp.k[j])
        scale = max(ref.v_inf(q) for q in sp.P) or mpf(1)
        assert rel_close(p, sp.P[j], scale), (name, "knot value", j)
    # C1 at every interior knot: left and right first derivatives agree
    for r in sp.live:
        i = sp.prev_live(r)
        if i is None:
            continue
        left = sp.eval_segment(i, sp.k[i + 1])[1]
        right = sp.eval_segment(r, sp.k[r])[1]
        scale = max(sp.seg_scale(i)[1] / sp.h[i], sp.seg_scale(r)[1] / sp.h[r], mpf(10) ** -300)
        assert rel_close(left, right, scale), (name, "C1", r)
    # the tangents the pyramids / blends produce equal the tangent-rule table of math.md
    for j in range(n):
        m = sp.tangents[j]
        c = sp.contract_tangent(j)
        scale = max([ref.v_inf(m), ref.v_inf(c)] + [sp.seg_scale(r)[1] / sp.h[r] for r in sp.live] + [mpf(1e-300)])
        assert rel_close(m, c, scale), (name, "tangent rule", j, m, c)
    # recursive / timed TPS: the B10 pyramid equals the ERRATA D form with dt = s (ERRATA D, last sentence)
    if sp.method == "tps" and sp.rule in ("power", "times"):
        other_form = ref.tps_timed if sp.rule == "power" else ref.tps_pyramid
        for r in sp.live:
            D1, s_prev, _ = sp._tps_previous_side(r)
            pyr = other_form(sp.P[r], sp.P[r + 1], D1, s_prev, sp.h[r])
            for w in W_SAMPLES:
                v = w * sp.h[r]
                assert rel_close(ref.vp_eval(pyr, v), ref.vp_eval(sp.seg[r], v), sp.seg_scale(r)[0]), \
                    (name, "ERRATA D vs pyramid", r)
    # recursive / timed CR: the Barry-Goldman pyramid equals app. 7.3.1 as corrected by ERRATA A5, and its
    # derivative equals 7.3.2 as printed
    if sp.method == "catmull_rom" and sp.rule in ("power", "times"):
        for r in sp.live:
            (Pa, sa, _), (Pb, sb, _) = sp._cr_sides(r)
            s = sp.h[r]
            D1, D2, D3 = ref.v_sub(sp.P[r], Pa), sp.D[r], ref.v_sub(Pb, sp.P[r + 1])
            for w in W_SAMPLES:
                v = w * s
                c1 = (s ** 2 * v - 2 * s * v ** 2 + v ** 3) / (sa * s * (sa + s))          # A5: s_r^2
                c2 = (sa * s * v + 2 * s * v ** 2 - v ** 3) / (s * s * (sa + s)) + (s * v ** 2 - v ** 3) / (s * s * (s + sb))
                c3 = (v ** 3 - s * v ** 2) / (s * sb * (s + sb))
                F = [p + c1 * x + c2 * y + c3 * z for p, x, y, z in zip(sp.P[r], D1, D2, D3)]
                e1 = (s ** 2 - 4 * s * v + 3 * v ** 2) / (sa * s * (sa + s))                 # 7.3.2
                e2 = (sa * s + 4 * s * v - 3 * v ** 2) / (s * s * (sa + s)) + (2 * s * v - 3 * v ** 2) / (s * s * (s + sb))
                e3 = (3 * v ** 2 - 2 * s * v) / (s * sb * (s + sb))
                dF = [e1 * x + e2 * y + e3 * z for x, y, z in zip(D1, D2, D3)]
                p, d1 = ref.vp_eval(sp.seg[r], v), ref.vp_eval(ref.vp_der(sp.seg[r]), v)
                S, Sd, _ = sp.seg_scale(r)
                assert rel_close(F, p, S) and rel_close(dF, d1, Sd / s), (name, "7.3.1 / 7.3.2", r)
    # chord deviation: exact maximum; TPS closed form (eq. 4 / eq. 10, ERRATA A10 / B5)
    devs, ats = [], []
    for r in range(n - 1):
        d, w = sp.chord_deviation(r)
        if r in sp.seg:
            Sd = sp.seg_scale(r)[1]
            if sp.method == "tps":
                cf = sp.tps_closed_form_deviation(r)
                assert abs(cf - d) <= mpf(10) ** -30 * Sd, (name, "TPS closed form", r, cf, d)
                if d > mpf(10) ** -30 * Sd:
                    assert abs(w - mpf(1) / 3) < mpf(10) ** -20, (name, "TPS max not at 1/3", r, w)
            if ref.v_norm(sp.D[r]) > 0 and d > 0:
                for x in (w, mpf(1) / 5, mpf(3) / 5):
                    G = ref.vp_eval(sp.seg[r], x * sp.h[r])
                    Pl = sp.P[r]
                    e = ref.v_scale(sp.D[r], 1 / ref.v_norm(sp.D[r]))
                    g = ref.v_sub(G, Pl)
                    direct = ref.v_norm(ref.v_sub(g, ref.v_scale(e, ref.v_dot(g, e))))
                    herm = sp.chord_deviation_hermite(r, x)
                    assert abs(direct - herm) <= mpf(10) ** -35 * Sd, (name, "Hermite distance form", r)
                    assert direct <= d * (1 + mpf(10) ** -30) + mpf(10) ** -35 * Sd, (name, "not the max", r)
        devs.append(d)
        ats.append(w)
    return devs, ats


def tangent_scale(sp, j):
    """Sd/h of the live segments that touch knot j (the d1 tolerance scale there)"""
    rs = [r for r in sp.live if r in (j - 1, j)] or sp.live
    return max([sp.seg_scale(r)[1] / sp.h[r] for r in rs] + [mpf(0)])


def variant_equal(sp, other, ts, name, what):
    for t in ts:
        r1, p1, a1, b1 = sp.evaluate(t)
        r2, p2, a2, b2 = other.evaluate(t)
        S = sp.seg_scale(r1)
        assert r1 == r2, (name, what, "segment")
        assert rel_close(p1, p2, S[0]) and rel_close(a1, a2, S[1] / S[2]) and \
            rel_close(b1, b2, S[1] / S[2] ** 2), (name, what, float(t))


def make_case(name, method, rule, param, points, start=None, end=None, dtypes=("float32", "float64")):
    case = build_inputs(name, method, rule, param, points, start, end, dtypes)
    sp = ref.Spline(case)
    float32 = "float32" in dtypes
    devs, ats = check_curve(sp, name)

    # --- samples: every distinct knot value, then w in W_SAMPLES per live segment ---
    knots_distinct = []
    for kv in sp.k:
        if not any(kv == x for x in knots_distinct):
            knots_distinct.append(kv)
    raw = []   # (t as float, is_knot_sample, knot mpf or None)
    for kv in knots_distinct:
        if kv == sp.k[-1] and kv != sp.k[0]:
            t = ref.to_param(kv, float32, floor=True)   # stay inside the domain [k_0, k_{n-1}]
        else:
            t = ref.to_param(kv, float32)
        raw.append((t, True, kv))
    for r in sp.live:
        for w in W_SAMPLES:
            raw.append((ref.to_param(sp.k[r] + w * sp.h[r], float32), False, None))
    seen = set()
    samples = []
    for t, is_knot, kv in raw:
        if t in seen:
            continue
        seen.add(t)
        tm = mpf(t)
        assert sp.k[0] <= tm <= sp.k[-1], (name, "sample outside the domain")
        if not is_knot:
            for x in knots_distinct:
                if tm == x:
                    is_knot, kv = True, x
        r, p, d1, d2 = sp.evaluate(tm)
        tol = sp.tolerance(r)
        s = {"t": t, "at_knot": is_knot, "p": fvec(p, tol[0]), "d1": fvec(d1, tol[1]), "d2": fvec(d2, tol[2]),
             "tol": fvec(tol)}
        if r is None:
            s["segment"], s["w"] = 0, 0.0
        else:
            s["segment"], s["w"] = r, fnum((tm - sp.k[r]) / sp.h[r])
            if is_knot:
                left = [i for i in sp.live if sp.k[i + 1] == kv]
                right = [i for i in sp.live if sp.k[i] == kv]
                if left and right:   # interior knot: both one-sided second derivatives at this t
                    s["d2_left"] = fvec(sp.eval_segment(left[0], tm)[2], sp.tolerance(left[0])[2])
                    s["d2_right"] = fvec(sp.eval_segment(right[0], tm)[2], sp.tolerance(right[0])[2])
        samples.append((t, s, r))
    samples.sort(key=lambda x: x[0])

    # derivatives against mpmath.diff (numerical differentiation at 50 digits) on a few samples
    for t, s, r in samples[:4] + samples[-2:]:
        if r is None:
            continue
        S, Sd, h = sp.seg_scale(r)
        for i in range(sp.dim):
            f = (lambda x, i=i, r=r: sp.eval_segment(r, x)[0][i])
            step = h * mpf(2) ** -(mp.prec + 20)   # mpmath's default step, scaled to the segment length
            g1 = mp.diff(f, mpf(t), 1, h=step)
            g2 = mp.diff(f, mpf(t), 2, h=step)
            _, a, b = sp.eval_segment(r, mpf(t))
            assert abs(g1 - a[i]) <= mpf(10) ** -30 * max(Sd / h, mpf(10) ** -300), (name, "d1 vs mp.diff")
            assert abs(g2 - b[i]) <= mpf(10) ** -25 * max(Sd / h ** 2, mpf(10) ** -300), (name, "d2 vs mp.diff")

    # beta = 0 power equals uniform TPS alpha = 1 / uniform CR alpha = 0.5 (ERRATA C), both directions
    ts = [mpf(s[0]) for s in samples]
    uni_alpha = 1.0 if method == "tps" else 0.5
    if rule == "power" and all(b == 0 for b in sp.beta):
        other = ref.Spline(dict(case, knots="uniform", alpha=uni_alpha))
        variant_equal(sp, other, ts, name, "beta=0 vs uniform")
    if rule == "uniform" and all(a == uni_alpha for a in sp.alpha):
        c2 = dict(case, knots="power", beta=0.0)
        del c2["alpha"]
        variant_equal(sp, ref.Spline(c2), ts, name, "uniform vs beta=0")

    out = dict(case)
    out.update({
        "knot_values": fvec(sp.k),
        "tangents": [fvec(m, tangent_scale(sp, j)) for j, m in enumerate(sp.tangents)],
        "chord_deviation": [fnum(d) for d in devs],
        "chord_deviation_at": [fnum(w) for w in ats],
        "loop_free": [sp.loop_free(r) for r in range(sp.n - 1)],
        "samples": [s for _, s, _ in samples],
    })
    return out


# ---------------------------------------------------------------------------------------------------
# case lists
# ---------------------------------------------------------------------------------------------------

def tag(x):
    return ("%.3g" % x).replace(".", "p").replace("-", "m")


def cases_for(method):
    M = "tps" if method == "tps" else "cr"
    canon_alpha = 1.0 if method == "tps" else 0.5
    out = []

    def add(name, rule, param_fn, pts_fn, start=None, end=None, dtypes=("float32", "float64")):
        rng = random.Random(seed_of(name))
        pts = pts_fn(rng)
        param = param_fn(rng, len(pts))
        st = start(rng, len(pts[0])) if callable(start) else start
        en = end(rng, len(pts[0])) if callable(end) else end
        out.append(make_case(name, method, rule, param, pts, st, en, dtypes))

    def rand_pts(dim, lo=5, hi=10):
        return lambda rng: r_points(rng, rng.randint(lo, hi), dim)

    const = (lambda v: (lambda rng, n: v))
    alpha_arr = (lambda rng, n: [rng.randint(16, 96) / 64.0 for _ in range(n - 1)])   # 0.25 .. 1.5
    beta_arr = (lambda rng, n: [rng.randint(0, 80) / 64.0 for _ in range(n - 1)])     # 0 .. 1.25
    times_fn = (lambda rng, n: r_times(rng, n))

    # --- random curves: (label, rule, param function, dims) ---
    if method == "tps":
        uni = [0.5, 1.0, 2.5, 3.5, 4.0, 5.0]
    else:
        uni = [0.5, 1.0, f32(0.3)]
    rules = []
    for a in uni:
        rules.append(("uniform_alpha_%s" % tag(a), "uniform", const(a), [1, 2, 3] if a == canon_alpha else None))
    rules.append(("uniform_alpha_per_segment", "uniform", alpha_arr, None))
    for b in [0.0, 0.5, f32(0.7), 1.0, 2.0]:
        rules.append(("power_beta_%s" % tag(b), "power", const(b), [1, 2, 3] if b == 0.5 else None))
    rules.append(("power_beta_per_segment", "power", beta_arr, None))
    rules.append(("times", "times", times_fn, [1, 2, 3]))
    rot = 0
    for label, rule, pf, dims in rules:
        if dims is None:
            dims = [[2, 3, 1][rot % 3]]
            rot += 1
        for d in dims:
            add("%s_random_%s_%dd" % (M, label, d), rule, pf, rand_pts(d))
    add("%s_random_power_beta_per_segment_4d" % M, "power", beta_arr, rand_pts(4))

    # --- end conditions ---
    zero = {"kind": "zero"}

    def tan(rng, dim):
        return {"kind": "tangent", "tangent": r_tangent(rng, dim)}
    ends = [("uniform_alpha_%s" % tag(canon_alpha), "uniform", const(canon_alpha)),
            ("power_beta_0p5", "power", const(0.5)), ("times", "times", times_fn)]
    for label, rule, pf in ends:
        add("%s_zero_start_%s_2d" % (M, label), rule, pf, rand_pts(2, 5, 5), start=zero)
        add("%s_tangent_start_%s_3d" % (M, label), rule, pf, rand_pts(3, 5, 5), start=tan)
        if method == "catmull_rom":
            add("%s_zero_end_%s_2d" % (M, label), rule, pf, rand_pts(2, 5, 5), end=zero)
            add("%s_tangent_end_%s_3d" % (M, label), rule, pf, rand_pts(3, 5, 5), end=tan)
            if rule == "power":
                add("%s_tangent_start_tangent_end_%s_2d" % (M, label), rule, pf, rand_pts(2, 5, 5), start=tan,
                    end=tan)
    if method == "tps":
        # the tangent is used as is, not multiplied by alpha
        add("tps_tangent_start_uniform_alpha_0p5_2d", "uniform", const(0.5), rand_pts(2, 5, 5), start=tan)
        add("tps_tangent_start_power_beta_1_2d", "power", const(1.0), rand_pts(2, 5, 5), start=tan)
        # alpha < 0: ERRATA B2's other loop-free range (loop_free true)
        add("tps_uniform_alpha_m1_2d", "uniform", const(-1.0), rand_pts(2, 5, 8))
    else:
        add("cr_tangent_start_tangent_end_uniform_alpha_0p3_2d", "uniform", const(f32(0.3)), rand_pts(2, 5, 5),
            start=tan, end=tan)
        add("cr_zero_start_zero_end_power_beta_1_2d", "power", const(1.0), rand_pts(2, 5, 5), start=zero, end=zero)

    # --- 2, 3, 4 points ---
    for n in (2, 3, 4):
        add("%s_n%d_uniform_alpha_%s_2d" % (M, n, tag(canon_alpha)), "uniform", const(canon_alpha), rand_pts(2, n, n))
        add("%s_n%d_power_beta_0p5_2d" % (M, n), "power", const(0.5), rand_pts(2, n, n))
        add("%s_n%d_times_2d" % (M, n), "times", times_fn, rand_pts(2, n, n))
    add("%s_n2_tangent_start_power_beta_0p5_2d" % M, "power", const(0.5), rand_pts(2, 2, 2), start=tan,
        end=tan if method == "catmull_rom" else None)
    add("%s_n2_zero_start_uniform_alpha_%s_2d" % (M, tag(canon_alpha)), "uniform", const(canon_alpha),
        rand_pts(2, 2, 2), start=zero, end=zero if method == "catmull_rom" else None)

    # --- repeated points ---
    def dup(positions, n=6, dim=2):
        def f(rng):
            pts = r_points(rng, n, dim)
            for dst, src in positions:
                pts[dst] = list(pts[src])
            return pts
        return f
    for b in (0.5, 1.0, 2.0):
        add("%s_duplicate_middle_power_beta_%s_2d" % (M, tag(b)), "power", const(b), dup([(3, 2)]))
    add("%s_duplicate_middle_power_beta_0_2d" % M, "power", const(0.0), dup([(3, 2)]))
    add("%s_duplicate_start_power_beta_0p5_2d" % M, "power", const(0.5), dup([(1, 0)]))
    add("%s_duplicate_end_power_beta_0p5_2d" % M, "power", const(0.5), dup([(5, 4)]))
    add("%s_duplicate_start_tangent_start_power_beta_0p5_2d" % M, "power", const(0.5), dup([(1, 0)]),
        start=tan)
    if method == "catmull_rom":
        add("cr_duplicate_end_tangent_end_power_beta_0p5_2d", "power", const(0.5), dup([(5, 4)]), end=tan)
        add("cr_duplicate_start_zero_start_power_beta_0p5_2d", "power", const(0.5), dup([(1, 0)]), start=zero)
    add("%s_two_duplicates_in_a_row_power_beta_0p5_3d" % M, "power", const(0.5), dup([(3, 2), (4, 2)], 7, 3))
    add("%s_duplicate_middle_power_beta_per_segment_2d" % M, "power", beta_arr, dup([(3, 2)]))
    add("%s_duplicate_middle_uniform_alpha_%s_2d" % (M, tag(canon_alpha)), "uniform", const(canon_alpha),
        dup([(3, 2)]))
    add("%s_duplicate_middle_times_2d" % M, "times", times_fn, dup([(3, 2)]))
    add("%s_all_coincident_power_beta_0p5_2d" % M, "power", const(0.5), dup([(i, 0) for i in range(1, 5)], 5))

    # --- collinear and long-then-short ---
    direction = [1.0, 0.5, -0.25]

    def on_line(offsets):
        return lambda rng: [[-50.0 + o * c for c in direction] for o in offsets]
    forward = [0, 2, 12, 14, 24, 26]                   # spacing 2, 10, 2, 10 ... (ratio 5)
    backward = [0, 16, 8, 24, 4, 20]                   # reverses at every point
    zigzag = lambda rng: [[-62.5, 0.0], [62.5, 0.0], [62.5, 0.125], [-62.5, 0.125], [-62.5, 0.25],
                          [62.5, 0.25]]  # lengths 125, 0.125, 125, ... (ratio 1000)
    for label, rule, pf in [("uniform_alpha_%s" % tag(canon_alpha), "uniform", const(canon_alpha)),
                            ("power_beta_0p5", "power", const(0.5))]:
        add("%s_collinear_forward_ratio5_%s_3d" % (M, label), rule, pf, on_line(forward))
        add("%s_collinear_backward_%s_3d" % (M, label), rule, pf, on_line(backward))
        add("%s_long_then_short_ratio1000_%s_2d" % (M, label), rule, pf, zigzag)

    # --- extreme scales, float64 only ---
    f64 = ("float64",)

    def scaled(factor, dim=2):
        return lambda rng: [[c * factor for c in p] for p in r_points(rng, rng.randint(5, 7), dim)]

    def offset(rng):
        p = [1.0e6, 1.0e6]
        pts = [list(p)]
        for _ in range(rng.randint(5, 7) - 1):
            p = [c + rng.randint(-1024, 1024) * 2.0 ** -20 for c in p]
            pts.append(list(p))
        return pts
    for label, rule, pf in [("uniform_alpha_%s" % tag(canon_alpha), "uniform", const(canon_alpha)),
                            ("power_beta_0p5", "power", const(0.5))]:
        add("%s_tiny_1em150_%s_2d" % (M, label), rule, pf, scaled(2.0 ** -500), dtypes=f64)
        add("%s_huge_1e150_%s_2d" % (M, label), rule, pf, scaled(2.0 ** 500), dtypes=f64)
        add("%s_large_offset_1e6_%s_2d" % (M, label), rule, pf, offset, dtypes=f64)
    add("%s_huge_1e150_power_beta_1_2d" % M, "power", const(1.0), scaled(2.0 ** 500), dtypes=f64)
    add("%s_tiny_1em150_power_beta_1_2d" % M, "power", const(1.0), scaled(2.0 ** -500), dtypes=f64)
    add("%s_big_timestamps_1e9_2d" % M, "times", lambda rng, n: [1.0e9 + 0.01 * j for j in range(n)],
        rand_pts(2), dtypes=f64)
    add("%s_big_timestamps_1e9_tangent_start_2d" % M, "times", lambda rng, n: [1.0e9 + 0.01 * j for j in range(n)],
        rand_pts(2), start=tan, dtypes=f64)

    names = [c["name"] for c in out]
    assert len(names) == len(set(names)), "duplicate case names"
    return out


def error_cases():
    out = []
    P3 = [[0.0, 0.0], [1.0, 2.0], [3.0, 1.0]]
    for method in ("tps", "catmull_rom"):
        M = "tps" if method == "tps" else "cr"

        def add(name, knots, points, error, **kw):
            c = {"name": "%s_%s" % (M, name), "method": method, "knots": knots, "points": points, "error": error}
            c.update(kw)
            if knots == "uniform" and "alpha" not in c:
                c["alpha"] = 0.5
            if knots == "power" and "beta" not in c:
                c["beta"] = 0.5
            out.append(c)
        add("zero_points", "uniform", [], "too_few_points")
        add("one_point", "uniform", [[1.0, 2.0]], "too_few_points")
        add("one_point_power", "power", [[1.0, 2.0]], "too_few_points")
        add("one_point_times", "times", [[1.0, 2.0]], "too_few_points", times=[0.0])
        add("nan_in_point", "uniform", [[0.0, 0.0], [1.0, "nan"], [3.0, 1.0]], "not_finite")
        add("inf_in_point", "power", [[0.0, 0.0], [1.0, 2.0], ["inf", 1.0]], "not_finite")
        add("minus_inf_in_point", "times", [["-inf", 0.0], [1.0, 2.0], [3.0, 1.0]], "not_finite",
            times=[0.0, 1.0, 2.0])
        add("inf_alpha", "uniform", P3, "not_finite", alpha="inf")
        add("nan_alpha_in_array", "uniform", P3, "not_finite", alpha=[0.5, "nan"])
        add("nan_beta", "power", P3, "not_finite", beta="nan")
        add("negative_beta", "power", P3, "bad_parameter", beta=-0.5)
        add("negative_beta_in_array", "power", P3, "bad_parameter", beta=[0.5, -0.25])
        add("alpha_array_too_short", "uniform", P3, "size_mismatch", alpha=[0.5])
        add("alpha_array_too_long", "uniform", P3, "size_mismatch", alpha=[0.5, 0.5, 0.5])
        add("beta_array_wrong_length", "power", P3, "size_mismatch", beta=[0.5, 0.5, 0.5])
        add("times_too_short", "times", P3, "size_mismatch", times=[0.0, 1.0])
        add("times_too_long", "times", P3, "size_mismatch", times=[0.0, 1.0, 2.0, 3.0])
        add("times_equal", "times", P3, "not_increasing", times=[0.0, 1.0, 1.0])
        add("times_decreasing", "times", P3, "not_increasing", times=[0.0, 2.0, 1.0])
        add("times_nan", "times", P3, "not_finite", times=[0.0, "nan", 2.0])
        add("mixed_dimension", "uniform", [[0.0, 0.0], [1.0, 2.0, 3.0], [3.0, 1.0]], "size_mismatch")
        add("start_tangent_wrong_dimension", "uniform", P3, "size_mismatch",
            start={"kind": "tangent", "tangent": [1.0, 2.0, 3.0]})
        add("start_tangent_not_finite", "power", P3, "not_finite", start={"kind": "tangent", "tangent": [1.0, "inf"]})
        if method == "catmull_rom":
            add("end_tangent_wrong_dimension", "power", P3, "size_mismatch",
                end={"kind": "tangent", "tangent": [1.0]})
        add("power_overflow_beta_2", "power", [[1e300, 1e300], [-1e300, -1e300], [1e300, -1e300]],
            "bad_parameter", beta=2.0)
    for c in out:   # the reference must reject each case with exactly the listed status
        try:
            ref.Spline(c)
        except ref.InvalidInput as e:
            assert e.kind == c["error"], (c["name"], e.kind, c["error"])
        else:
            raise AssertionError(c["name"] + " was accepted")
    return out


def write(path, obj):
    text = json.dumps(obj, indent=1, sort_keys=True, allow_nan=False) + "\n"
    with open(path, "w", encoding="utf-8", newline="\n") as f:
        f.write(text)
    return len(text)


def main():
    root = os.path.dirname(HERE)
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=os.path.join(root, "tests", "vectors"), help="output directory")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    head = {"format": 1, "generator": "reference/generate.py", "digits": ref.DIGITS, "tolerance": TOLERANCE}
    for fname, method in (("tps.json", "tps"), ("catmull_rom.json", "catmull_rom")):
        cases = cases_for(method)
        size = write(os.path.join(args.out, fname), dict(head, cases=cases))
        print("%s: %d cases, %d bytes" % (fname, len(cases), size))
    errs = error_cases()
    size = write(os.path.join(args.out, "errors.json"), {"format": 1, "cases": errs})
    print("errors.json: %d cases, %d bytes" % (len(errs), size))


if __name__ == "__main__":
    main()
