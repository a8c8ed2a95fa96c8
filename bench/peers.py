"""The Python side of the threepoint benchmark: our Python API against the libraries a Python user
would otherwise pick, on the same control points, and against the C++ batch sampler.

    .venv/bin/python bench/peers.py [--quick] [--json FILE] [--cpp-bench PATH] [--points FILE]

Workload: N random control points (fixed seed, uniform in [-100, 100]^3, float64), 100 points per
segment at w = i/100 plus the end point, the Catmull-Rom variants uniform (alpha = 0.5) and
centripetal (beta = 0.5), all with the `extend` end condition (docs/math.md sect. 1).

* ours:    tp.CatmullRomSpline(points, alpha=0.5 | beta=0.5).sample(100), and tp.ThreePointSpline
           (beta=0.5) for reference; sample() as it comes (every core for an output this large) and
           with workers=1 (one thread);
* scipy:   numpy-vectorised Catmull-Rom tangents + scipy.interpolate.CubicHermiteSpline, one
           vectorised call at the same parameters;
* splines: splines.CatmullRom (its uniform grid, or alpha=0.5 for centripetal) with the extend
           tangents given as its clamped end conditions, evaluate() at the same parameters.

Each peer's output is checked against ours (max |difference| / max |coordinate| <= 1e-9) on every
segment: the end tangents are the same by construction. The points are written to a raw float64
file that bench/js/peers.mjs and `threepoint_bench --sample-only` read, so all three languages
compute the same curve.
"""

from __future__ import annotations

import argparse
import gc
import json
import os
import platform
import subprocess
import sys
import time
from importlib import metadata
from pathlib import Path

import numpy as np

SEED = 20240605
PER_SEGMENT = 100
DIM = 3
TOLERANCE = 1e-9
ROOT = Path(__file__).resolve().parent.parent


def log(msg: str) -> None:
    print(msg, flush=True)


def best_of(repeats: int, f):
    """Best wall time of `repeats` calls of f (seconds) and the last result."""
    best, out = float("inf"), None
    gc.collect()
    gc.disable()  # no collection inside a timing; none between the calls either, which would evict the caches
    try:
        for _ in range(repeats):
            out = None  # free the previous result first, as a caller that drops it would
            t0 = time.perf_counter()
            out = f()
            best = min(best, time.perf_counter() - t0)
    finally:
        gc.enable()
    return best, out


def control_points(n: int, seed: int = SEED) -> np.ndarray:
    return np.random.default_rng(seed).uniform(-100.0, 100.0, (n, DIM))


# ---- the Catmull-Rom tangents in numpy (docs/math.md sect. 1, paper eq. (3) and (9)) -------------
def uniform_knots(p: np.ndarray) -> np.ndarray:
    return np.arange(len(p), dtype=np.float64)


def centripetal_knots(p: np.ndarray) -> np.ndarray:
    h = np.sqrt(np.linalg.norm(np.diff(p, axis=0), axis=1))  # |D|^0.5
    return np.concatenate(([0.0], np.cumsum(h)))


def cr_tangents(p: np.ndarray, knots: np.ndarray) -> np.ndarray:
    """m_j = (h_j q_{j-1} + h_{j-1} q_j) / (h_{j-1} + h_j); with `extend` m_0 = q_0, m_{n-1} = q_{n-2}.
    On uniform knots this is (P_{j+1} - P_{j-1}) / 2, the classic alpha = 0.5."""
    h = np.diff(knots)
    q = np.diff(p, axis=0) / h[:, None]
    m = np.empty_like(p)
    m[1:-1] = (h[1:, None] * q[:-1] + h[:-1, None] * q[1:]) / (h[:-1] + h[1:])[:, None]
    m[0], m[-1] = q[0], q[-1]
    return m


def sample_parameters(knots: np.ndarray, per: int) -> np.ndarray:
    """t = k_r + (i/per) h_r for every segment r and i < per, then the domain end."""
    w = np.arange(per, dtype=np.float64) / per
    t = (knots[:-1, None] + w[None, :] * np.diff(knots)[:, None]).ravel()
    return np.append(t, knots[-1])


# ---- the implementations ---------------------------------------------------------------------
VARIANTS = {  # name: (our constructor keyword, knot function, C++ --sample-only method)
    "uniform CR": ({"alpha": 0.5}, uniform_knots, "uniform-cr"),
    "centripetal CR": ({"beta": 0.5}, centripetal_knots, "centripetal-cr"),
}


def ours(p: np.ndarray, variant: str, per: int):
    import threepoint as tp

    if variant == "recursive TPS":
        return tp.ThreePointSpline(p, beta=0.5)
    return tp.CatmullRomSpline(p, **VARIANTS[variant][0])


def scipy_build(p: np.ndarray, variant: str):
    from scipy.interpolate import CubicHermiteSpline

    knots = VARIANTS[variant][1](p)
    return CubicHermiteSpline(knots, p, cr_tangents(p, knots), axis=0), knots


def splines_build(p: np.ndarray, variant: str):
    import splines

    knots = VARIANTS[variant][1](p)
    m = cr_tangents(p, knots)
    # lists, not arrays: splines compares an end condition with the string 'natural'
    ends = (list(m[0]), list(m[-1]))
    if variant == "uniform CR":
        return splines.CatmullRom(p, endconditions=ends)
    return splines.CatmullRom(p, alpha=0.5, endconditions=ends)


def rel_diff(a: np.ndarray, b: np.ndarray, p: np.ndarray) -> float:
    if a.shape != b.shape:
        return float("inf")
    return float(np.max(np.abs(a - b)) / np.max(np.abs(p)))


def cpp_sample_only(exe: str, method: str, per: int, points_file: Path, repeats: int, workers: int) -> dict:
    out = subprocess.run([exe, "--sample-only", method, str(per), str(DIM), str(points_file), str(repeats), str(workers)],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def sample_into(c, per: int, ref: np.ndarray, repeats: int, **kw) -> float | None:
    """Best time of c.sample(per, out=buf, **kw) into one reused array (no allocation; checked against
    ref, the result of sample()), or None where the API has no out=."""
    buf = np.full_like(ref, np.nan)
    try:
        c.sample(per, out=buf, **kw)
    except TypeError:
        return None
    if not np.array_equal(buf, ref):
        raise AssertionError("sample(out=) differs from sample()")
    return best_of(repeats, lambda: c.sample(per, out=buf, **kw))[0]


def one_thread(c, per: int, ref: np.ndarray, repeats: int) -> float:
    """Best time of c.sample(per, workers=1), checked to be ref bit for bit."""
    t, out = best_of(repeats, lambda: c.sample(per, workers=1))
    if not np.array_equal(out, ref):
        raise AssertionError("sample(workers=1) differs from sample()")
    return t


def versions() -> dict:
    v = {"python": platform.python_version(), "numpy": np.__version__}
    for name in ("threepoint", "scipy", "splines"):
        try:
            v[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            v[name] = None
    return v


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="1,000 control points instead of 10,000; no Table 1 size")
    ap.add_argument("--json", type=Path, help="write the figures here")
    ap.add_argument("--cpp-bench", default=str(ROOT / "build/bench/threepoint_bench"),
                    help="threepoint_bench, for the C++ side of the same work (--sample-only)")
    ap.add_argument("--points", type=Path, default=ROOT / "build/bench/peers-points.f64",
                    help="where to write the control points for the other languages")
    ap.add_argument("--n", type=int, help="number of control points (default 10,000; quick 1,000)")
    a = ap.parse_args()

    n = a.n or (1000 if a.quick else 10000)
    per = PER_SEGMENT
    # quick: our calls take a tenth of a millisecond there, so more of them for a stable best
    reps_fast, reps_scipy, reps_splines = (20, 2, 1) if a.quick else (10, 3, 1)
    p = control_points(n)
    a.points.parent.mkdir(parents=True, exist_ok=True)
    p.astype("<f8").tofile(a.points)
    samples = (n - 1) * per + 1
    rows: list[dict] = []
    ver = versions()
    rows.append({"kind": "python_machine", **ver, "platform": platform.platform(), "cores": os.cpu_count()})
    rows.append({"kind": "workload", "points": n, "per_segment": per, "dim": DIM, "samples": samples, "seed": SEED,
                 "scalar": "double", "range": [-100, 100], "points_file": os.path.relpath(a.points, ROOT)})
    log(f"  workload: {n} control points x {per} per segment, {DIM}-D double ({samples} samples), seed {SEED}")
    log("  versions: " + ", ".join(f"{k} {v}" for k, v in ver.items()))

    def add(lang_impl: str, variant: str, build_s: float, eval_s: float, total_s: float, diff, note: str = "",
            out_s: float | None = None, one_s: float | None = None, one_out_s: float | None = None):
        row = {"kind": "peer", "lang": "python", "impl": lang_impl, "variant": variant, "points": n,
               "per_segment": per, "samples": samples, "build_ms": build_s * 1e3, "eval_ms": eval_s * 1e3,
               "eval_out_ms": None if out_s is None else out_s * 1e3,
               "total_ms": total_s * 1e3, "ns_per_point": total_s / samples * 1e9,
               "max_rel_diff": diff, "agrees": None if diff is None else bool(diff <= TOLERANCE),
               "compared": "all segments (same extend end tangents)" if diff is not None else "", "note": note,
            "one_thread_eval_ms": None if one_s is None else one_s * 1e3,
            "one_thread_eval_out_ms": None if one_out_s is None else one_out_s * 1e3}
        rows.append(row)
        agree = "" if diff is None else f"  diff {diff:.1e} ({'ok' if diff <= TOLERANCE else 'DIFFERS'})"
        into = "" if out_s is None else f"  sample(out=) {out_s*1e3:.2f} ms"
        if one_s is not None:
            into += f"  one thread: sample() {one_s*1e3:.2f} ms, sample(out=) {one_out_s*1e3:.2f} ms"
        log(f"  {lang_impl:<10} {variant:<15} build {build_s*1e3:9.2f} ms  eval {eval_s*1e3:10.2f} ms  "
            f"total {total_s*1e3:10.2f} ms{agree}{into}")

    reference: dict[str, np.ndarray] = {}
    for variant in ("uniform CR", "centripetal CR", "recursive TPS"):
        ours(p, variant, per).sample(per)  # warm-up
        b, c = best_of(reps_fast, lambda: ours(p, variant, per))
        e, out = best_of(reps_fast, lambda: c.sample(per))
        t, _ = best_of(reps_fast, lambda: ours(p, variant, per).sample(per))
        reference[variant] = out
        o = sample_into(c, per, out, reps_fast)
        e1 = one_thread(c, per, out, reps_fast)
        o1 = sample_into(c, per, out, reps_fast, workers=1)
        add("threepoint", variant, b, e, t, None, "sample() returns a new array; sample(out=) writes into a reused one; "
            f"both on every core ({os.cpu_count()}) for an output this large, and on one with workers=1", o, e1, o1)
    for variant in VARIANTS:
        b, (sp, knots) = best_of(reps_scipy, lambda: scipy_build(p, variant))
        e, out = best_of(reps_scipy, lambda: sp(sample_parameters(knots, per)))
        t, out2 = best_of(reps_scipy, lambda: (lambda s: s[0](sample_parameters(s[1], per)))(scipy_build(p, variant)))
        add("scipy", variant, b, e, t, max(rel_diff(out, reference[variant], p), rel_diff(out2, reference[variant], p)),
            "CubicHermiteSpline with numpy Catmull-Rom tangents; parameters built in numpy")
    for variant in VARIANTS:
        log(f"  splines {variant}: a Python loop over {samples} parameters, one run ...")
        b, sp = best_of(reps_splines, lambda: splines_build(p, variant))
        t_par = sample_parameters(np.asarray(sp.grid, dtype=np.float64), per)
        e, out = best_of(reps_splines, lambda: sp.evaluate(t_par))
        add("splines", variant, b, e, b + e, rel_diff(np.asarray(out), reference[variant], p),
            "CatmullRom(endconditions = the extend tangents); evaluate() loops in Python")

    # the same work in C++ (threepoint_bench --sample-only on the same points) against Python sample()
    # The same work as the C++ batch sampler (which writes into a reused buffer) is sample(out=); where
    # the API has no out=, sample(). sample() with its new array is shown beside it.
    def versus_cpp(label: str, variant: str, pts_file: Path, new_s: float, out_s, count: int, reps: int,
                   workers: int):
        method = {"recursive TPS": "recursive-tps"}.get(variant) or VARIANTS[variant][2]
        cpp = cpp_sample_only(a.cpp_bench, method, per, pts_file, reps, workers)
        py_s = new_s if out_s is None else out_s
        py_ns = py_s / count * 1e9
        ratio = py_ns / cpp["ns_per_point"]
        rows.append({"kind": "python_vs_cpp", "workload": label, "variant": variant, "points": cpp["points"],
                     "per_segment": per, "dim": DIM, "samples": count, "python_call": "sample()" if out_s is None
                     else "sample(out=)", "threads": "every core" if workers == 0 else workers,
                     "python_ns_per_point": py_ns, "python_new_array_ns_per_point":
                     new_s / count * 1e9, "cpp_ns_per_point": cpp["ns_per_point"], "cpp_fresh_buffer_ns_per_point":
                     cpp["fresh_buffer_ms"] * 1e6 / count, "ratio": ratio, "met": bool(ratio <= 1.5)})
        log(f"  Python vs C++ {label:<14} {variant:<15} {'one thread' if workers else 'every core':<10} "
            f"{rows[-1]['python_call']:<12} {py_ns:7.3f} ns/point"
            f" (new array {new_s / count * 1e9:.3f})  C++ {cpp['ns_per_point']:7.3f}"
            f"  -> {ratio:.2f}x (target <= 1.5x: {'MET' if ratio <= 1.5 else 'NOT MET'})")

    if not Path(a.cpp_bench).exists():
        log(f"  {a.cpp_bench} not found: no comparison with C++")
    else:
        # one thread against curve::sample, every core against curve::sample_parallel
        for row in [r for r in rows if r["kind"] == "peer" and r["impl"] == "threepoint"]:
            out_1 = None if row["one_thread_eval_out_ms"] is None else row["one_thread_eval_out_ms"] / 1e3
            versus_cpp("peers workload", row["variant"], a.points, row["one_thread_eval_ms"] / 1e3, out_1, samples,
                       reps_fast, 1)
            out_s = None if row["eval_out_ms"] is None else row["eval_out_ms"] / 1e3
            versus_cpp("peers workload", row["variant"], a.points, row["eval_ms"] / 1e3, out_s, samples, reps_fast, 0)
        if not a.quick:  # the paper's size: 1,000,000 control points, as the C++ batch sampler
            big_n = 1000000
            big = control_points(big_n, SEED + 1)
            big_file = a.points.with_name("table1-points.f64")
            big.astype("<f8").tofile(big_file)
            log(f"  Table 1 size: {big_n} control points x {per} (2.4 GB of output) ...")
            c = ours(big, "recursive TPS", per)
            e, buf = best_of(3, lambda: c.sample(per, workers=1))
            o = sample_into(c, per, buf, 3, workers=1)
            del c, buf
            versus_cpp("Table 1 size", "recursive TPS", big_file, e, o, (big_n - 1) * per + 1, 3, 1)
            big_file.unlink()

    if a.json:
        a.json.parent.mkdir(parents=True, exist_ok=True)
        a.json.write_text("[\n" + ",\n".join("  " + json.dumps(r) for r in rows) + "\n]\n")
        log(f"  figures written to {os.path.relpath(a.json)}")
    bad = [r for r in rows if r.get("agrees") is False]
    for r in bad:
        log(f"  DISAGREEMENT: {r['impl']} {r['variant']} differs from ours by {r['max_rel_diff']:.2e}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
