"""Independent high-precision reference for threepoint (Three-Point-Splines and Catmull-Rom).

Everything is computed with mpmath at 50 significant digits. The curves are built from the paper's own
forms, not from the cubic Hermite coefficient form of the C++ core:

* uniform TPS        -- point-blend form, paper eq. (1)
* recursive TPS      -- the pyramid of ERRATA B10 (consistent with line 1 of appendix 7.2.1)
* timed TPS          -- ERRATA D
* uniform CR         -- difference form, paper eq. (3)
* recursive/timed CR -- Barry-Goldman pyramid (Yuksel, Schaefer & Keyser 2011; ERRATA A5 / C)

End conditions are realised with virtual control points wherever possible. Each segment is stored as a
vector polynomial in its local, unnormalised parameter v = t - k_r (the paper's v of eq. (7); for the
uniform forms v = u). Derivatives are exact polynomial derivatives; generate.py cross-checks them against
mpmath.diff. The rules that choose knots, tangents, end conditions, skipped segments, the evaluation side,
the chord deviation and the loop predicate follow docs/math.md (sections 1-4).
"""

from mpmath import mp, mpf
from mpmath.libmp import mpf_pos, round_floor, round_nearest

mp.dps = 50
DIGITS = 50
DOUBLE_MAX = mpf(2) ** 1024 - mpf(2) ** 971  # largest finite double, for the overflow rule of math.md sect. 1


class InvalidInput(Exception):
    """Input rejected by math.md section 4; .kind is the status name."""

    def __init__(self, kind, message):
        super().__init__(message)
        self.kind = kind


# ---------------------------------------------------------------------------------------------------
# Rounding of mpf values to binary floating point (exact, no double rounding).
# ---------------------------------------------------------------------------------------------------

def round_to_bits(x, bits, floor=False):
    """x rounded to a binary float with `bits` significant bits (nearest-even, or floor); returns mpf."""
    x = mpf(x)
    return mp.make_mpf(mpf_pos(x._mpf_, bits, round_floor if floor else round_nearest))


def to_double(x):
    """Nearest double of an mpf (the value written to JSON)."""
    return float(round_to_bits(x, 53))


def to_param(x, float32, floor=False):
    """A sample parameter: nearest (or floor) float32-representable value if float32 is tested, else double."""
    return float(round_to_bits(x, 24 if float32 else 53, floor))


# ---------------------------------------------------------------------------------------------------
# Scalar polynomials (ascending coefficient lists of mpf) and vector polynomials (one per coordinate).
# ---------------------------------------------------------------------------------------------------

def p_add(a, b):
    n = max(len(a), len(b))
    return [(a[i] if i < len(a) else mpf(0)) + (b[i] if i < len(b) else mpf(0)) for i in range(n)]


def p_scale(a, c):
    return [c * x for x in a]


def p_mul(a, b):
    out = [mpf(0)] * (len(a) + len(b) - 1)
    for i, x in enumerate(a):
        for j, y in enumerate(b):
            out[i + j] += x * y
    return out


def p_eval(a, x):
    acc = mpf(0)
    for c in reversed(a):
        acc = acc * x + c
    return acc


def p_der(a):
    return [i * a[i] for i in range(1, len(a))] or [mpf(0)]


def p_subst_scale(a, h):
    """a(h*w) as a polynomial in w."""
    return [c * h ** i for i, c in enumerate(a)]


def vp_const(P):
    return [[mpf(x)] for x in P]


def vp_add(A, B):
    return [p_add(a, b) for a, b in zip(A, B)]


def vp_mul(A, s):
    """vector polynomial times scalar polynomial"""
    return [p_mul(a, s) for a in A]


def vp_blend(terms):
    """sum of (scalar polynomial weight, constant vector) pairs"""
    dim = len(terms[0][1])
    out = [[mpf(0)] for _ in range(dim)]
    for wpoly, P in terms:
        out = vp_add(out, [p_scale(wpoly, mpf(x)) for x in P])
    return out


def vp_lerp(A, B, lam):
    """(1 - lam) A + lam B, lam a scalar polynomial: one level of a de Casteljau/Neville pyramid"""
    one_minus = p_add([mpf(1)], p_scale(lam, -1))
    return vp_add(vp_mul(A, one_minus), vp_mul(B, lam))


def vp_eval(A, x):
    return [p_eval(a, x) for a in A]


def vp_der(A):
    return [p_der(a) for a in A]


# ---------------------------------------------------------------------------------------------------
# Small vector helpers
# ---------------------------------------------------------------------------------------------------

def v_sub(a, b):
    return [x - y for x, y in zip(a, b)]


def v_add(a, b):
    return [x + y for x, y in zip(a, b)]


def v_scale(a, c):
    return [c * x for x in a]


def v_dot(a, b):
    return sum((x * y for x, y in zip(a, b)), mpf(0))


def v_norm(a):
    return mp.sqrt(v_dot(a, a))


def v_inf(a):
    return max((abs(x) for x in a), default=mpf(0))


def tps_pyramid(P0, P1, D1, s_prev, s_r):
    """Recursive TPS segment as a polynomial in v in [0, s_r], ERRATA B10 pyramid:
    L01 = P_r + (v/s_{r-1}) D1, L12 = P_r + (v/s_r) D2, M = (1-w) L01 + w L12, F = (1-w) M + w L12."""
    w = [mpf(0), 1 / s_r]
    L01 = vp_add(vp_const(P0), vp_mul(vp_const(D1), [mpf(0), 1 / s_prev]))
    L12 = vp_lerp(vp_const(P0), vp_const(P1), w)
    M = vp_lerp(L01, L12, w)
    return vp_lerp(M, L12, w)


def tps_timed(P0, P1, D1, dt_prev, dt_r):
    """Timed TPS segment, ERRATA D: F = P_r + (dt_r/dt_{r-1}) a(w) D1 + (2w^2 - w^3) D2, a(w) = w(w-1)^2,
    w = (t - t_r)/dt_r; returned as a polynomial in v = t - t_r."""
    w = [mpf(0), 1 / dt_r]
    wm1 = p_add(w, [mpf(-1)])
    a = p_mul(w, p_mul(wm1, wm1))
    b = p_add(p_scale(p_mul(w, w), 2), p_scale(p_mul(w, p_mul(w, w)), -1))
    return vp_blend([([mpf(1)], P0), (p_scale(a, dt_r / dt_prev), D1), (b, v_sub(P1, P0))])


# ---------------------------------------------------------------------------------------------------
# Input handling (math.md section 4)
# ---------------------------------------------------------------------------------------------------

def _num(x):
    """JSON number or the strings "nan", "inf", "-inf" -> mpf (non-finite stays non-finite)."""
    if isinstance(x, str):
        return {"nan": mp.nan, "inf": mp.inf, "-inf": -mp.inf}[x]
    return mpf(x)


def _finite(x):
    return mp.isfinite(x)


def _per_segment(value, name, n, nonneg):
    if isinstance(value, list):
        if len(value) != n - 1:
            raise InvalidInput("size_mismatch", "%s has %d values, expected n-1 = %d" % (name, len(value), n - 1))
        vals = [_num(v) for v in value]
    else:
        vals = [_num(value)] * (n - 1)
    for v in vals:
        if not _finite(v):
            raise InvalidInput("not_finite", "%s is not finite" % name)
        if nonneg and v < 0:
            raise InvalidInput("bad_parameter", "%s must be >= 0" % name)
    return vals


def _end(spec, dim, which):
    kind = (spec or {"kind": "extend"})["kind"]
    if kind == "tangent":
        T = spec["tangent"]
        if len(T) != dim:
            raise InvalidInput("size_mismatch", "%s tangent has dimension %d, points %d" % (which, len(T), dim))
        T = [_num(x) for x in T]
        if not all(_finite(x) for x in T):
            raise InvalidInput("not_finite", "%s tangent is not finite" % which)
        return ("tangent", T)
    if kind not in ("extend", "zero"):
        raise InvalidInput("bad_parameter", "unknown end condition " + kind)
    return (kind, None)


class Spline:
    """One curve of the contract. Build with a case dict as in tests/vectors/*.json (inputs only)."""

    def __init__(self, case):
        self.method = case["method"]
        self.rule = case["knots"]
        pts = case["points"]
        if len(pts) < 2:
            raise InvalidInput("too_few_points", "need at least 2 points, got %d" % len(pts))
        dim = len(pts[0])
        if dim < 1 or any(len(p) != dim for p in pts):
            raise InvalidInput("size_mismatch", "points of mixed dimension")
        P = [[_num(x) for x in p] for p in pts]
        if not all(_finite(x) for p in P for x in p):
            raise InvalidInput("not_finite", "a point is not finite")
        n = len(P)
        self.n, self.dim, self.P = n, dim, P
        self.start = _end(case.get("start"), dim, "start")
        self.end = _end(case.get("end"), dim, "end") if self.method == "catmull_rom" else ("extend", None)

        D = [v_sub(P[j + 1], P[j]) for j in range(n - 1)]
        self.D = D
        # knot rules, math.md sect. 1 table
        if self.rule == "uniform":
            self.alpha = _per_segment(case["alpha"], "alpha", n, nonneg=False)
            h = [mpf(1)] * (n - 1)  # paper sect. 2: u in [0, 1] per segment
            k0 = mpf(0)
        elif self.rule == "power":
            self.beta = _per_segment(case["beta"], "beta", n, nonneg=True)
            h = []
            for j in range(n - 1):
                length = v_norm(D[j])
                # eq. (7): s_j = ||D_{j+1,j}||^beta; beta = 0 gives 1 even for coincident points (ERRATA E)
                s = mpf(1) if self.beta[j] == 0 else length ** self.beta[j]
                if s > DOUBLE_MAX:
                    raise InvalidInput("bad_parameter", "knot interval %d overflows" % j)
                h.append(s)
            k0 = mpf(0)
        elif self.rule == "times":
            t = case["times"]
            if len(t) != n:
                raise InvalidInput("size_mismatch", "times has %d values, expected %d" % (len(t), n))
            t = [_num(x) for x in t]
            if not all(_finite(x) for x in t):
                raise InvalidInput("not_finite", "a time is not finite")
            h = []
            for j in range(n - 1):
                if not t[j + 1] > t[j]:
                    raise InvalidInput("not_increasing", "times must increase strictly")
                h.append(t[j + 1] - t[j])  # ERRATA D: dt_j
            k0 = t[0]
        else:
            raise InvalidInput("bad_parameter", "unknown knot rule " + self.rule)
        self.h = h
        # ERRATA A1: cumulative knots k_{j+1} = k_j + h_j
        self.k = [k0]
        for j in range(n - 1):
            self.k.append(self.k[-1] + h[j])
        self.live = [j for j in range(n - 1) if h[j] > 0]  # math.md sect. 1: h = 0 segments are skipped
        self.seg = {}
        for r in self.live:
            self.seg[r] = self._build_tps(r) if self.method == "tps" else self._build_cr(r)
        self.tangents = [self._tangent(j) for j in range(n)]

    # -- neighbours that look through skipped segments (math.md sect. 1, "Degenerate geometry") --------
    def prev_live(self, r):
        for i in range(r - 1, -1, -1):
            if self.h[i] > 0:
                return i
        return None

    def next_live(self, r):
        for i in range(r + 1, self.n - 1):
            if self.h[i] > 0:
                return i
        return None

    # -- TPS ------------------------------------------------------------------------------------------
    def _tps_previous_side(self, r):
        """(D1, s_prev, c_prev): incoming difference, its parameter length and its uniform factor."""
        i = self.prev_live(r)
        if i is not None:
            c = self.alpha[i] if self.rule == "uniform" else mpf(1)
            return v_sub(self.P[r], self.P[i]), self.h[i], c
        kind, T = self.start
        if kind == "extend":  # P_{-1} = 2P_r - P_{r+1}, h_{-1} = h_r, c_{-1} = c_r
            c = self.alpha[r] if self.rule == "uniform" else mpf(1)
            return self.D[r], self.h[r], c
        if kind == "zero":  # virtual P_{-1} = P_r: D1 = 0
            return [mpf(0)] * self.dim, mpf(1), mpf(1)
        # explicit tangent: eq. (12) with s_{-1} = 1 -> virtual P_{-1} = P_r - T one parameter unit before;
        # uniform: used as is, i.e. the factor of the incoming term is 1, not alpha (math.md End conditions)
        return list(T), mpf(1), mpf(1)

    def _build_tps(self, r):
        P0, P1 = self.P[r], self.P[r + 1]
        D1, s_prev, c_prev = self._tps_previous_side(r)
        s_r = self.h[r]
        Pm1 = v_sub(P0, D1)  # P_{r-1}, real or virtual
        if self.rule == "uniform":
            a_in, a_out = c_prev, self.alpha[r]  # alpha of chord D_{r,r-1} and of D_{r+1,r} (sect. 2)
            # eq. (1), each alpha taken from the chord it multiplies:
            w_m1 = [mpf(0), -a_in, 2 * a_in, -a_in]                                  # -a u^3 + 2a u^2 - a u
            w_0 = [mpf(1), a_in, -3 - 2 * a_in + a_out, 2 + a_in - a_out]           # 2u^3-(3+a)u^2+au+1
            w_p1 = [mpf(0), mpf(0), 3 - a_out, a_out - 2]                           # (a-2)u^3+(3-a)u^2
            assert max(abs(x) for x in p_add(p_add(w_m1, w_0), w_p1)[1:]) == 0  # weights sum to 1 (ERRATA C)
            return vp_blend([(w_m1, Pm1), (w_0, P0), (w_p1, P1)])
        if self.rule == "power":
            return tps_pyramid(P0, P1, D1, s_prev, s_r)
        return tps_timed(P0, P1, D1, s_prev, s_r)

    # -- CR -------------------------------------------------------------------------------------------
    def _cr_sides(self, r):
        """(P_a, s_a, f_a), (P_b, s_b, f_b): real or virtual outer points, their parameter lengths and, for
        the uniform eq. (3), the factor of the start / end term."""
        P0, P1, s_r = self.P[r], self.P[r + 1], self.h[r]
        uni = self.rule == "uniform"
        i = self.prev_live(r)
        if i is not None:
            left = (self.P[i], self.h[i], self.alpha[i] if uni else None)
        else:
            kind, T = self.start
            if kind == "extend":    # P_{-1} = 2P_r - P_{r+1}, h_{-1} = h_r, c_{-1} = c_r
                left = (v_sub(v_scale(P0, 2), P1), s_r, self.alpha[r] if uni else None)
            elif kind == "zero":    # P_{-1} = P_{r+1}: D_{r+1,r-1} = 0, Barry-Goldman tangent 0 with s_{-1} = s_r
                left = (list(P1), s_r, self.alpha[r] if uni else None)
            elif uni:               # eq. (3) term with factor 1/2 and P_{-1} = P_{r+1} - 2T gives m = T
                left = (v_sub(P1, v_scale(T, 2)), mpf(1), mpf(1) / 2)
            else:                   # eq. (9) with s_{-1} = s_r: (q_{-1} + q_r)/2 = T  ->  q_{-1} = 2T - q_r
                left = (v_add(v_sub(P0, v_scale(T, 2 * s_r)), self.D[r]), s_r, None)
        k = self.next_live(r)
        if k is not None:
            right = (self.P[k + 1], self.h[k], self.alpha[r] if uni else None)
        else:
            kind, T = self.end
            if kind == "extend":    # P_n = 2P_{n-1} - P_{n-2}, h_{n-1} = h_{n-2}
                right = (v_sub(v_scale(P1, 2), P0), s_r, self.alpha[r] if uni else None)
            elif kind == "zero":    # P_n = P_{n-2}
                right = (list(P0), s_r, self.alpha[r] if uni else None)
            elif uni:               # eq. (3) end term with factor 1/2 and P_{r+2} = P_r + 2T
                right = (v_add(P0, v_scale(T, 2)), mpf(1), mpf(1) / 2)
            else:                   # eq. (9) with s_{r+1} = s_r: (q_r + q_{r+1})/2 = T
                right = (v_sub(v_add(P1, v_scale(T, 2 * s_r)), self.D[r]), s_r, None)
        return left, right

    def _build_cr(self, r):
        P1, P2 = self.P[r], self.P[r + 1]
        (P0, s_a, f_a), (P3, s_b, f_b) = self._cr_sides(r)
        if self.rule == "uniform":
            # eq. (3): alpha a(u) D_{r+1,r-1} + alpha u^2(u-1) D_{r+2,r} + u^2(3-2u) D_{r+1,r} + P_r,
            # the start factor from the chord entering P_r, the end factor from this chord (sect. 2)
            a = [mpf(0), mpf(1), mpf(-2), mpf(1)]       # u(u-1)^2
            c = [mpf(0), mpf(0), mpf(-1), mpf(1)]       # u^2(u-1)
            e = [mpf(0), mpf(0), mpf(3), mpf(-2)]       # u^2(3-2u)
            return vp_blend([(p_scale(a, f_a), v_sub(P2, P0)), (p_scale(c, f_b), v_sub(P3, P1)),
                             (e, self.D[r]), ([mpf(1)], P1)])
        # Barry-Goldman pyramid in v on knots t0 = -s_{r-1}, t1 = 0, t2 = s_r, t3 = s_r + s_{r+1}
        t0, t1, t2, t3 = -s_a, mpf(0), self.h[r], self.h[r] + s_b

        def lam(ta, tb):  # (v - ta) / (tb - ta)
            return [-ta / (tb - ta), 1 / (tb - ta)]

        A1 = vp_lerp(vp_const(P0), vp_const(P1), lam(t0, t1))
        A2 = vp_lerp(vp_const(P1), vp_const(P2), lam(t1, t2))
        A3 = vp_lerp(vp_const(P2), vp_const(P3), lam(t2, t3))
        B1 = vp_lerp(A1, A2, lam(t0, t2))
        B2 = vp_lerp(A2, A3, lam(t1, t3))
        return vp_lerp(B1, B2, lam(t1, t2))

    # -- tangents m_j: derivative of the adjacent non-skipped segment ----------------------------------
    def _tangent(self, j):
        for r in range(j, self.n - 1):
            if self.h[r] > 0:
                return vp_eval(vp_der(self.seg[r]), mpf(0))
        for r in range(j - 1, -1, -1):
            if self.h[r] > 0:
                return vp_eval(vp_der(self.seg[r]), self.h[r])
        return [mpf(0)] * self.dim  # all points coincide: constant curve, zero derivatives

    def contract_tangent(self, j):
        """m_j straight from the tangent-rule table of math.md (used only as a cross-check)."""
        def q(i):
            return v_scale(self.D[i], 1 / self.h[i])

        def c(i):
            if self.rule != "uniform":
                return mpf(1)
            return self.alpha[i] if self.method == "tps" else 2 * self.alpha[i]
        i = self.prev_live(j)      # nearest i < j with h_i > 0
        k = j if (j < self.n - 1 and self.h[j] > 0) else self.next_live(j)   # nearest i >= j
        if i is None and k is None:
            return [mpf(0)] * self.dim
        if self.method == "tps":
            if i is not None:
                return v_scale(q(i), c(i))
            kind, T = self.start
            return v_scale(q(k), c(k)) if kind == "extend" else ([mpf(0)] * self.dim if kind == "zero" else T)
        if i is None:
            kind, T = self.start
            return v_scale(q(k), c(k)) if kind == "extend" else ([mpf(0)] * self.dim if kind == "zero" else T)
        if k is None:
            kind, T = self.end
            return v_scale(q(i), c(i)) if kind == "extend" else ([mpf(0)] * self.dim if kind == "zero" else T)
        hi, hk = self.h[i], self.h[k]
        return v_scale(v_add(v_scale(q(i), hk), v_scale(q(k), hi)), c(i) / (hi + hk))

    # -- evaluation -----------------------------------------------------------------------------------
    def locate(self, t):
        """Segment of t per math.md "Evaluation and domain" (right-continuous, last knot -> last live)."""
        t = mpf(t)
        if not self.live:
            return None
        if t >= self.k[-1]:
            return self.live[-1]
        for r in self.live:
            if self.k[r] <= t < self.k[r + 1]:
                return r
        return self.live[0]  # t before the domain (not used by the generator)

    def eval_segment(self, r, t):
        """position, d/dt and d^2/dt^2 of segment r's polynomial at global parameter t (v = t - k_r)."""
        F = self.seg[r]
        v = mpf(t) - self.k[r]
        d1 = vp_der(F)
        return vp_eval(F, v), vp_eval(d1, v), vp_eval(vp_der(d1), v)

    def evaluate(self, t):
        r = self.locate(t)
        if r is None:
            return None, list(self.P[0]), [mpf(0)] * self.dim, [mpf(0)] * self.dim
        return (r,) + self.eval_segment(r, t)

    # -- chord deviation (math.md sect. 2) ------------------------------------------------------------
    def chord_deviation(self, r):
        """(max distance, w where attained) for segment r; exact maximum over [0, 1]."""
        if self.h[r] == 0:
            return mpf(0), mpf(0)
        h = self.h[r]
        G = [p_subst_scale(c, h) for c in self.seg[r]]        # F(h w) as polynomials in w
        G = vp_add(G, vp_const(v_scale(self.P[r], -1)))       # F - P_r
        Dv = self.D[r]
        L = v_norm(Dv)
        if L > 0:   # remove the component along the chord: distance from the infinite line
            e = v_scale(Dv, 1 / L)
            along = [mpf(0)]
            for ci, ei in zip(G, e):
                along = p_add(along, p_scale(ci, ei))
            G = [p_add(ci, p_scale(along, -ei)) for ci, ei in zip(G, e)]
        # else: P_r = P_{r+1}, distance from the point P_r (math.md sect. 2)
        dd = [mpf(0)]
        for ci in G:
            dd = p_add(dd, p_mul(ci, ci))
        scale = self.seg_scale(r)[1]
        big = max(abs(x) for x in dd)
        if big <= (scale * mpf(10) ** -42) ** 2:
            return mpf(0), mpf(0)     # identically zero up to 50-digit rounding (straight segment)
        dd = [x / big for x in dd]    # normalise; the location of the maximum does not change
        dp = p_der(dd)
        ddp = p_der(dp)
        while len(dp) > 1 and abs(dp[-1]) < mpf(10) ** -45:
            dp = dp[:-1]
        cands = [mpf(0), mpf(1)]
        if len(dp) > 1:
            try:
                roots = mp.polyroots(list(reversed(dp)), maxsteps=400, extraprec=400, cleanup=True)
            except mp.NoConvergence:  # clustered roots: more steps and working precision
                roots = mp.polyroots(list(reversed(dp)), maxsteps=4000, extraprec=2000, cleanup=True)
            for z in roots:
                z = mp.mpc(z)
                if abs(z.imag) < mpf(10) ** -8 and -mpf(10) ** -8 <= z.real <= 1 + mpf(10) ** -8:
                    x = min(max(z.real, mpf(0)), mpf(1))
                    for _ in range(60):  # Newton polish on d/dw d^2 = 0 (double roots converge linearly)
                        g2 = p_eval(ddp, x)
                        if g2 == 0:
                            break
                        step = p_eval(dp, x) / g2
                        x2 = x - step
                        if not (0 <= x2 <= 1):
                            break
                        x = x2
                        if abs(step) < mpf(10) ** -55:
                            break
                    cands.append(x)
        best_w, best = mpf(0), mpf(-1)
        for x in sorted(cands):
            val = p_eval(dd, x)
            if val > best * (1 + mpf(10) ** -40) + mpf(10) ** -60:
                best_w, best = x, val
        return mp.sqrt(max(best, mpf(0)) * big), best_w

    def chord_deviation_hermite(self, r, w):
        """math.md sect. 2 form d^2 = w^2 (1-w)^2 ||(1-w) A - w B||^2 (cross-check only)."""
        h = self.h[r]
        e = v_scale(self.D[r], 1 / v_norm(self.D[r]))

        def perp(x):
            return v_sub(x, v_scale(e, v_dot(x, e)))
        A = v_scale(perp(self.tangents[r]), h)
        B = v_scale(perp(self.tangents[r + 1]), h)
        return w * (1 - w) * v_norm(v_sub(v_scale(A, 1 - w), v_scale(B, w)))

    def tps_closed_form_deviation(self, r):
        """eq. (4) / ERRATA A10 (uniform) and eq. (10), 7.2.2 line 1 / ERRATA B5 (recursive, timed)."""
        D1, s_prev, c_prev = self._tps_previous_side(r)
        D2 = self.D[r]
        n1, n2 = v_norm(D1), v_norm(D2)
        if n1 == 0:
            return mpf(0)
        if n2 == 0:
            sin_t = mpf(1)  # P_r = P_{r+1}: distance from the point, the whole incoming term counts
        else:
            # sin(theta) = (1 - cos^2 theta)^(1/2) of eq. (4), evaluated as the normalised perpendicular
            # part || D1/||D1|| - cos(theta) D2/||D2|| || of the 7.1.2 derivation (ERRATA A8): 1 - cos^2
            # itself would cancel to 25 digits for nearly collinear chords
            e1, e2 = v_scale(D1, 1 / n1), v_scale(D2, 1 / n2)
            sin_t = v_norm(v_sub(e1, v_scale(e2, v_dot(e1, e2))))
        if self.rule == "uniform":
            return mpf(4) / 27 * abs(c_prev) * n1 * sin_t                  # ERRATA A10
        return mpf(4) / 27 * (self.h[r] / s_prev) * n1 * sin_t             # 7.2.2: ||D1|| s_r/s_{r-1} sin

    # -- loop predicate (math.md sect. 3) -------------------------------------------------------------
    def loop_free(self, r):
        if self.h[r] == 0:
            return True
        if self.method == "tps":
            lam = self.alpha[r] if self.rule == "uniform" else mpf(1)   # ERRATA B2 / B3
            return bool(lam < 4)   # B2: loop-free for 0 <= alpha < 4, and no loop inside [0, 1] for alpha < 0
        if self.rule != "power":
            return False
        if self.beta[r] != mpf(0.5):
            return False
        i, k = self.prev_live(r), self.next_live(r)
        if i is None:
            if self.start[0] != "extend":
                return False
        elif self.beta[i] != mpf(0.5):
            return False
        if k is None:
            if self.end[0] != "extend":
                return False
        elif self.beta[k] != mpf(0.5):
            return False
        return True

    # -- tolerance scale (brief / reference/README.md) ------------------------------------------------
    def seg_scale(self, r):
        """(S, Sd, h) of segment r with inf norms."""
        h = self.h[r]
        m0, m1 = self.tangents[r], self.tangents[r + 1]
        Dn = v_inf(self.D[r])
        Sd = max(Dn, h * v_inf(m0), h * v_inf(m1))
        S = max(v_inf(self.P[r]), v_inf(self.P[r + 1]), Sd)
        return S, Sd, h

    def tolerance(self, r):
        if r is None:
            return [max(v_inf(p) for p in self.P), mpf(0), mpf(0)]
        S, Sd, h = self.seg_scale(r)
        K = max(abs(self.k[r]), abs(self.k[r + 1])) / h if self.rule == "power" else mpf(0)
        return [S * (1 + K), Sd / h * (1 + K), Sd / h ** 2 * (1 + K)]
