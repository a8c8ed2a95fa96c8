"""Writes the benchmark report (docs/benchmarks.md) and its chart (docs/img/benchmarks.png) from the
figures of one run of bench/run.sh: cpp.json (bench/bench.cpp), python.json (bench/peers.py) and
js.json (bench/js/peers.mjs). Every target of issue 5 is judged here, from the numbers alone, and
printed as MET or NOT MET.

    .venv/bin/python bench/report.py [--results bench/results] [--md docs/benchmarks.md]
                                     [--png docs/img/benchmarks.png] [--load "0.1 0.2 0.3"] [--elapsed S]
"""

from __future__ import annotations

import argparse
import datetime as dt
import json
import math
import os
import platform
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
METHODS = ["uniform CR", "uniform TPS", "centripetal CR", "centripetal CR (intervals)", "recursive TPS"]
IVL = "centripetal CR (intervals)"  # the same curve from its three knot intervals
PAPER_SECONDS = {"uniform CR": 1295, "uniform TPS": 908, "centripetal CR": 2009, "recursive TPS": 699}
PAPER_PERCENT = {"uniform CR": 65, "uniform TPS": 45, "centripetal CR": 100, "recursive TPS": 35}
CONFIGS = [("double", 2), ("double", 3), ("float", 2), ("float", 3)]
CR_VARIANTS = ["uniform CR", "centripetal CR"]
TOLERANCE = 1e-9


# ---- reading -------------------------------------------------------------------------------------
def load(path: Path) -> list[dict]:
    if not path.exists():
        return []
    return json.loads(path.read_text())


def kind(rows: list[dict], k: str) -> list[dict]:
    return [r for r in rows if r.get("kind") == k]


def one(rows: list[dict], k: str) -> dict:
    found = kind(rows, k)
    return found[0] if found else {}


# ---- formatting ----------------------------------------------------------------------------------
def g(x: float, digits: int = 3) -> str:
    """Three significant digits, no exponent for ordinary sizes."""
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    if x == 0:
        return "0"
    mag = math.floor(math.log10(abs(x)))
    if mag >= 6 or mag <= -4:
        return f"{x:.{digits - 1}e}"
    return f"{x:.{max(0, digits - 1 - mag)}f}"


def rate(ns_per_point: float) -> str:
    return f"{1e9 / ns_per_point:.3g}" if ns_per_point else "-"


def table(header: list[str], rows: list[list[str]], align: str | None = None) -> str:
    align = align or "l" + "r" * (len(header) - 1)
    sep = ["---:" if a == "r" else "---" for a in align]
    lines = ["| " + " | ".join(header) + " |", "| " + " | ".join(sep) + " |"]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(lines)


def status(ok: bool | None) -> str:
    return "n/a" if ok is None else ("**MET**" if ok else "**NOT MET**")


# ---- the machine -----------------------------------------------------------------------------
def read_first(path: str, prefix: str) -> str:
    try:
        for line in open(path):
            if line.startswith(prefix):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return "unknown"


def caches() -> str:
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return "unknown"
    parts = []
    for line in out.splitlines():
        name, _, value = line.partition(":")
        if name.strip() in ("L1d cache", "L2 cache", "L3 cache"):
            parts.append(f"{name.strip().split()[0]} {value.strip()}")
    return ", ".join(parts) or "unknown"


def git_commit() -> str:
    try:
        rev = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                             check=True).stdout.strip()
        own = [":!docs/benchmarks.md", ":!docs/img/benchmarks.png", ":!bench/results"]  # what a run writes
        dirty = subprocess.run(["git", "-C", str(ROOT), "status", "--porcelain", "--untracked-files=no", "--", ".",
                                *own], capture_output=True, text=True, check=True).stdout.strip()
        return rev + (" (with uncommitted changes)" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


# ---- the targets -----------------------------------------------------------------------------
class Targets:
    def __init__(self) -> None:
        self.rows: list[tuple[str, str, bool | None]] = []

    def add(self, name: str, measured: str, ok: bool | None) -> None:
        self.rows.append((name, measured, ok))

    def markdown(self) -> str:
        return table(["target", "measured", "result"], [[n, m, status(ok)] for n, m, ok in self.rows], "llc")

    def summary(self) -> tuple[int, int]:
        judged = [ok for _, _, ok in self.rows if ok is not None]
        return sum(judged), len(judged)


def peer_rows(rows: list[dict]) -> dict[tuple[str, str], dict]:
    return {(r["impl"], r["variant"]): r for r in kind(rows, "peer")}


def judge(cpp: list[dict], py: list[dict], js: list[dict]) -> Targets:
    t = Targets()
    batch = {(r["scalar"], r["dim"]): r for r in kind(cpp, "batch")}
    for cfg in [("double", 3), ("float", 3)]:
        r = batch.get(cfg)
        t.add(f"C++ batch sampling, output stored, {cfg[0]} 3-D: >= 80% of the streaming-store bandwidth",
              f"{100 * r['fraction']:.1f}% ({g(r['stored_gbps'])} of {g(r['stream_store_gbps'])} GB/s)" if r else "not run",
              r["fraction"] >= 0.8 if r else None)
    t1 = {(r["scalar"], r["dim"], r["method"]): r for r in kind(cpp, "table1")}
    if t1:
        vals = [(f"{s} {d}-D", t1[(s, d, "recursive TPS")]["ratio_to_centripetal_cr"]) for s, d in CONFIGS]
        measured = ", ".join(f"{c} {v:.3f}" for c, v in vals)
        div = {(r["scalar"], r["dim"]): r for r in kind(cpp, "divider")}
        short = [(s, d) for (s, d), (_, v) in zip(CONFIGS, vals) if v > 0.35 and (s, d) in div]
        if short:  # what the divider alone would allow, from the same run
            measured += "; " + "; ".join(
                f"{s} {d}-D: recursive TPS {g(t1[(s, d, 'recursive TPS')]['ns_per_point'])} ns per point, of which its "
                f"division and 2 roots take {g(div[(s, d)]['recursive_tps_ns'])} ns at the divider's full throughput; "
                f"centripetal CR {g(t1[(s, d, 'centripetal CR')]['ns_per_point'])} ns, of which its "
                f"{div[(s, d)].get('centripetal_cr_divisions', 4)} divisions and "
                f"{4 if 'centripetal_cr_divisions' in div[(s, d)] else 6} "
                f"roots take {g(div[(s, d)]['centripetal_cr_ns'])} ns (floor of the ratio "
                f"{div[(s, d)]['recursive_tps_ns'] / div[(s, d)]['centripetal_cr_ns']:.2f})" for s, d in short)
        if all((s, d, IVL) in t1 for s, d in CONFIGS):
            measured += ("; against centripetal CR from its three knot intervals (4 divisions, 6 roots): " + ", ".join(
                f"{s} {d}-D {t1[(s, d, 'recursive TPS')]['ratio_to_centripetal_cr_intervals']:.3f}" for s, d in CONFIGS))
        t.add("One-shot: recursive TPS <= 0.35 of centripetal CR (each scalar and dimension)",
              measured, all(v <= 0.35 for _, v in vals))
        vals = [(f"{s} {d}-D", t1[(s, d, "uniform TPS")]["ns_per_point"] / t1[(s, d, "uniform CR")]["ns_per_point"])
                for s, d in CONFIGS]
        t.add("One-shot: uniform TPS below uniform CR (time ratio < 1)",
              ", ".join(f"{c} {v:.2f}" for c, v in vals), all(v < 1 for _, v in vals))
    stream = kind(cpp, "stream")
    if stream:
        worst = max(stream, key=lambda r: r["sample_p99"])
        t.add("C++ stream: sample p99 < 20 ns (every configuration)",
              f"highest p99 {g(worst['sample_p99'])} ns ({worst['method']}, {worst['scalar']} {worst['dim']}-D)",
              worst["sample_p99"] < 20)
        worst = max(stream, key=lambda r: r["push_p99"])
        mean = max(r["push_mean"] for r in stream)
        t.add("C++ stream: push < 100 ns (p99, every configuration)",
              f"highest p99 {g(worst['push_p99'])} ns ({worst['method']}, {worst['scalar']} {worst['dim']}-D); "
              f"highest mean {g(mean)} ns", worst["push_p99"] < 100)
    vs = kind(py, "python_vs_cpp")
    if vs:
        t.add("Python sample() within 1.5x of the C++ batch sampler, same work (`sample(out=)` into a reused array, "
              "as the C++ sampler; one thread against `curve::sample`, every core against `curve::sample_parallel`)",
              ", ".join(f"{r['variant']} ({r['workload']}, {threads(r)}) {r['ratio']:.2f}x" for r in vs),
              all(r["met"] for r in vs))
    peers = peer_rows(py)
    vals = [(v, peers[("scipy", v)]["eval_ms"] / peers[("threepoint", v)]["eval_ms"]) for v in CR_VARIANTS
            if ("scipy", v) in peers and ("threepoint", v) in peers]
    if vals:
        measured = ", ".join(f"{v} {x:.1f}x" for v, x in vals)
        # beside it, sample(workers=1): our speed on one core, as scipy runs
        single = [(v, peers[("scipy", v)]["eval_ms"] / peers[("threepoint", v)]["one_thread_eval_ms"]) for v, _ in vals
                  if peers[("threepoint", v)].get("one_thread_eval_ms")]
        if single:
            measured += "; on one thread (`workers=1`): " + ", ".join(f"{v} {x:.1f}x" for v, x in single)
            floor = store_floor_ns(cpp, py)
            if floor and not all(x >= 20 for _, x in single):
                need = min(peers[("scipy", v)]["eval_ms"] for v, _ in vals) * 1e6 / peers[("scipy", vals[0][0])]["samples"] / 20
                measured += (f" (20x on one thread needs at most {g(need)} ns per point; one core's streaming stores "
                             f"alone take {g(floor)} ns per point for this output)")
        t.add(f"Python sample() >= 20x faster than scipy, same workload (both return a new array; sample() splits an "
              f"output of 4 MiB or more per thread across the cores, {(one(py, 'python_machine') or {}).get('cores', '?')} "
              "here; scipy runs on one)",
              measured, all(x >= 20 for _, x in vals))
    jpeers = peer_rows(js)
    for impl, need in (("curve-interpolator", 10), ("three.js", 30)):
        vals = [(v, jpeers[(impl, v)]["eval_ms"] / jpeers[("threepoint", v)]["eval_ms"]) for v in CR_VARIANTS
                if (impl, v) in jpeers and ("threepoint", v) in jpeers]
        if vals:
            measured = ", ".join(f"{v} {x:.1f}x" for v, x in vals)
            if not all(x >= need for _, x in vals):
                ns = min(jpeers[(impl, v)]["eval_ms"] for v, _ in vals) * 1e6 / jpeers[(impl, vals[0][0])]["samples"]
                ours = min(jpeers[("threepoint", v)]["eval_ms"] for v, _ in vals) * 1e6 / jpeers[("threepoint", vals[0][0])]["samples"]
                measured += f" ({need}x needs at most {g(ns / need)} ns per point; ours {g(ours)})"
            t.add(f"TypeScript sampling into a Float64Array >= {need}x faster than {impl}",
                  measured, all(x >= need for _, x in vals))
    checked = [r for r in kind(py, "peer") + kind(js, "peer") if r.get("agrees") is not None]
    if checked:
        worst = max(checked, key=lambda r: r["max_rel_diff"])
        t.add("Every peer computes our curve: max |difference| / max |coordinate| <= 1e-9 (check, not a speed target)",
              f"{len(checked)} peer runs, largest {worst['max_rel_diff']:.1e} ({worst['impl']}, {worst['variant']})",
              all(r["agrees"] for r in checked))
    growth = kind(cpp, "growth")
    if len(growth) >= 2:
        big = beyond_l2(growth)
        slope = growth_slope(big)
        t.add("Growth: batch sampling time linear in the number of points (check: log-log slope <= 1.15 from "
              f"{big[0]['points']:,} to {big[-1]['points']:,} control points, where the output exceeds a core's L2 cache)",
              f"slope {slope:.2f} (over all sizes from {growth[0]['points']:,}: {growth_slope(growth):.2f})",
              slope <= 1.15)
    return t


def threads(r: dict) -> str:
    """The threads of a python_vs_cpp row (rows from before sample_parallel ran on one)."""
    n = r.get("threads", 1)
    return "one thread" if n == 1 else f"{n}" if isinstance(n, str) else f"{n} threads"


def store_floor_ns(cpp: list[dict], py: list[dict]) -> float | None:
    """ns per point that one core's streaming stores alone take for the peers' output (3 doubles a
    point), at the bandwidth the double 3-D batch run measured."""
    b = next((r for r in kind(cpp, "batch") if (r["scalar"], r["dim"]) == ("double", 3)), None)
    w = one(py, "workload")
    if not b or not w:
        return None
    return w["dim"] * 8 / b["stream_store_gbps"]


def l2_bytes() -> int:
    """The L2 cache of one core (sysfs), 2 MiB where it cannot be read."""
    try:
        for idx in Path("/sys/devices/system/cpu/cpu0/cache").glob("index*"):
            if (idx / "level").read_text().strip() == "2":
                size = (idx / "size").read_text().strip()
                mult = {"K": 1024, "M": 1024 * 1024}.get(size[-1], 1)
                return int(size.rstrip("KM")) * mult
    except (OSError, ValueError):
        pass
    return 2 * 1024 * 1024


def growth_output_bytes(r: dict) -> int:
    return ((r["points"] - 1) * 10 + 1) * 3 * 8  # double 3-D, 10 per segment


def beyond_l2(growth: list[dict]) -> list[dict]:
    """The growth rows whose output does not fit in one core's L2 cache (all rows if fewer than two do)."""
    big = [r for r in growth if growth_output_bytes(r) > l2_bytes()]
    return big if len(big) >= 2 else growth


def growth_slope(growth: list[dict]) -> float:
    xs = [math.log(r["points"]) for r in growth]
    ys = [math.log(r["ns_per_point"] * r["points"]) for r in growth]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)


def measured_methods(t1: dict) -> list[str]:
    """The Table 1 methods measured in every configuration (older results lack the intervals' row)."""
    return [m for m in METHODS if all((s, d, m) in t1 for s, d in CONFIGS)]


# ---- the report ------------------------------------------------------------------------------
def section_table1(cpp: list[dict], machine: dict) -> str:
    t1 = {(r["scalar"], r["dim"], r["method"]): r for r in kind(cpp, "table1")}
    if not t1:
        return "Not run.\n"
    n, per = machine.get("points", 1000000), machine.get("per_segment", 100)
    out = [f"{n:,} random control points (uniform in [-100, 100]), {per} interpolated points per segment, "
           "alpha = beta = 0.5, every point computed from its 3 or 4 control points alone (the `*_at` "
           "functions of `oneshot.hpp`, each inlined into its loop: no per-segment precomputation; the address of the "
           "control points is hidden from the compiler for every point, so nothing computed from them is kept from one "
           f"point to the next). The harness adds no arithmetic of its own: the parameters w = i / {per} come from a table, "
           "and each coordinate of every result is kept alive by an empty asm statement that takes it in a register. "
           f"Best of {machine.get('repeats', 3)}. "
           "Per point, recursive TPS takes one division and two square roots (s_r / s_(r-1) = (|D_r|^2 / "
           "|D_(r-1)|^2)^(1/4)). Centripetal CR (`catmull_rom_recursive_at`) computes eq. (9)'s weights from the two "
           "knot ratios s_r / s_(r-1) and s_r / s_(r+1): four square roots and two divisions (four in float, where "
           "roots take half as long and the products that would save divisions cost more than they save). *Centripetal "
           "CR (intervals)* is the same curve from its three knot intervals s, the library's form before: six square "
           "roots and four divisions. The paper does not "
           "say how its CR was computed. The uniform variants take none. The paper used an Intel Core i7-6700 at "
           "3.4 GHz and gcc 5.4.0.",
           "", "Time relative to centripetal CR, beside the paper's Table 1:", ""]
    hdr = ["method", "paper (s)", "paper"] + [f"{s} {d}-D" for s, d in CONFIGS]
    rows = []
    methods = measured_methods(t1)
    for m in methods:
        rows.append([m, str(PAPER_SECONDS.get(m, "-")), f"{PAPER_PERCENT[m]}%" if m in PAPER_PERCENT else "-"]
                    + [f"{100 * t1[(s, d, m)]['ratio_to_centripetal_cr']:.0f}%" for s, d in CONFIGS])
    out += [table(hdr, rows), "", "ns per point (points per second):", ""]
    rows = [[m] + [f"{g(t1[(s, d, m)]['ns_per_point'])} ({rate(t1[(s, d, m)]['ns_per_point'])})" for s, d in CONFIGS]
            for m in methods]
    out += [table(["method"] + [f"{s} {d}-D" for s, d in CONFIGS], rows)]
    div = {(r["scalar"], r["dim"]): r for r in kind(cpp, "divider")}
    if div:
        out += ["", "What the divider alone takes, measured in the same run: square roots and divisions of the scalar "
                "type at full throughput (eight independent chains of scalar instructions), times the number each "
                "method needs per point. Where a method's time is near its divider time, the divider sets it; "
                "what is left is the rest of the evaluation (loads, differences, dot products, the Hermite sum) "
                "that did not overlap with it.", ""]
        rows = []
        for s_, d in CONFIGS:
            if (s_, d) not in div:
                continue
            r = div[(s_, d)]
            tps, cr = t1[(s_, d, "recursive TPS")]["ns_per_point"], t1[(s_, d, "centripetal CR")]["ns_per_point"]
            row = [f"{s_} {d}-D", g(r["sqrt_ns"]), g(r["div_ns"]), g(r["recursive_tps_ns"]), g(tps),
                   f"{r.get('centripetal_cr_divisions', 4)} + {4 if 'centripetal_cr_divisions' in r else 6}: "
                   f"{g(r['centripetal_cr_ns'])}", g(cr), f"{r['recursive_tps_ns'] / r['centripetal_cr_ns']:.2f}",
                   f"{tps / cr:.2f}"]
            if "centripetal_cr_intervals_ns" in r and (s_, d, IVL) in t1:
                ivl = t1[(s_, d, IVL)]["ns_per_point"]
                row += [g(r["centripetal_cr_intervals_ns"]), g(ivl),
                        f"{r['recursive_tps_ns'] / r['centripetal_cr_intervals_ns']:.2f}", f"{tps / ivl:.2f}"]
            else:
                row += ["-"] * 4
            rows.append(row)
        out.append(table(["scalar, dim", "ns per root", "ns per division", "recursive TPS: 1 + 2, ns",
                          "recursive TPS, measured", "centripetal CR: divisions + roots, ns", "centripetal CR, measured",
                          "ratio of the divider times", "ratio measured", "intervals: 4 + 6, ns", "intervals, measured",
                          "ratio of the divider times", "ratio measured"], rows, "lrrrrrrrrrrrr"))
    return "\n".join(out) + "\n"


def section_batch(cpp: list[dict], py: list[dict]) -> str:
    batch = kind(cpp, "batch")
    if not batch:
        return "Not run.\n"
    out = ["Recursive TPS (beta = 0.5) built once into Hermite segments (`curve<T, N>`), then "
           "`curve::sample(100, out)` into a buffer that was written before (so no page faults are timed). "
           "*Stored* writes every point; *accumulated* evaluates the same points and only sums them. The "
           "physical limit is a loop of the widest non-temporal (streaming) stores the target has (64 bytes with "
           "AVX-512) writing the same number of bytes into the same buffer; the fraction is the sampler's share "
           "of that bandwidth; both best of 5. The sampler also reads its segments (144 bytes each for double 3-D, 6% of what it "
           "writes at 100 points per segment), which the limit does not.", ""]
    rows = []
    for r in batch:
        mb = r["points"] * r["dim"] * (8 if r["scalar"] == "double" else 4) / 1e6
        rows.append([f"{r['scalar']} {r['dim']}-D", f"{r['points']:,}", f"{mb:,.0f}", g(r["stored_ns_per_point"]),
                     rate(r["stored_ns_per_point"]), g(r["stored_gbps"]), g(r["accumulated_ns_per_point"]),
                     rate(r["accumulated_ns_per_point"]), g(r["stream_store_gbps"]), f"{100 * r['fraction']:.1f}%",
                     status(r["fraction"] >= 0.8) if r["dim"] == 3 else "-"])
    out.append(table(["scalar, dim", "samples", "MB written", "stored ns/point", "points/s", "GB/s",
                      "accumulated ns/point", "points/s", "streaming store GB/s", "sampler / streaming store",
                      "target (>= 80%, 3-D)"], rows))
    par = [r for r in batch if r.get("parallel_ns_per_point")]
    if par:
        out += ["", f"One core's stores do not reach the memory's bandwidth on this machine. `curve::sample_parallel` "
                f"splits the same work into contiguous runs of segments, one per core ({par[0]['threads']} here), "
                "against streaming stores on as many threads (each writing its own share), in the same run:", ""]
        out.append(table(["scalar, dim", "threads", "ns/point", "points/s", "GB/s", "streaming stores GB/s",
                          "sampler / streaming stores", "speed-up over one thread"],
                         [[f"{r['scalar']} {r['dim']}-D", str(r["threads"]), g(r["parallel_ns_per_point"]),
                           rate(r["parallel_ns_per_point"]), g(r["parallel_gbps"]), g(r["parallel_stream_store_gbps"]),
                           f"{100 * r['parallel_fraction']:.0f}%",
                           f"{r['stored_ns_per_point'] / r['parallel_ns_per_point']:.2f}x"] for r in par], "lrrrrrrr"))
    vs = [r for r in kind(py, "python_vs_cpp") if r["workload"] == "peers workload"]
    if vs:
        cr = next((r for r in vs if r["variant"] == "centripetal CR"), None)
        out += ["", f"By method, at the peers' workload ({vs[0]['points']:,} control points x {vs[0]['per_segment']}, "
                "3-D double; `threepoint_bench --sample-only`): once the segments are built, every method samples "
                "at the same cost.", ""]
        rows = [[r["variant"], g(r["cpp_ns_per_point"]), rate(r["cpp_ns_per_point"]),
                 f"{100 * r['cpp_ns_per_point'] / cr['cpp_ns_per_point']:.0f}%" if cr else "-"] for r in vs]
        out.append(table(["method", "ns/point", "points/s", "vs centripetal CR"], rows))
    return "\n".join(out) + "\n"


def section_stream(cpp: list[dict], machine: dict) -> str:
    stream = kind(cpp, "stream")
    if not stream:
        return "Not run.\n"
    runs = stream[0].get("runs", 2)
    spread = (f"Each row is run {runs} times, in rounds of one run of every row, so that its runs are spread "
              "over the whole section and a moment when the host is busy (a whole distribution shifts for some "
              "100 ms, longer than one run) falls on one of them, not all" if runs > 2 else "Each row is run twice")
    out = [f"`stream<T, N>`: {machine.get('stream_pushes', 200000):,} pushes of random points; after each push "
           "4 samples along the newest final segment. Each call timed alone with `rdtscp` (timer overhead "
           f"subtracted), ns per call. {spread}; for each call the run with the lower p99 is "
           "shown with its mean (every other figure here is a best of several too), and the worst case is that of all runs. "
           "One row is run first and not reported: the first row a process "
           "measured had twice the p99 push time of the same row measured later, whatever its "
           "configuration, while its mean was unchanged. The worst case includes whatever the operating system did during the run "
           "(interrupts, preemption by other processes); p99 is the real-time figure. Targets: sample p99 < 20 ns, "
           "push p99 < 100 ns.", ""]
    rows = [[r["method"], r["scalar"], str(r["dim"]), g(r["push_mean"]), g(r["push_p99"]), g(r["push_worst"]),
             g(r["sample_mean"]), g(r["sample_p99"]), g(r["sample_worst"]),
             status(r["push_p99"] < 100 and r["sample_p99"] < 20)] for r in stream]
    out.append(table(["method", "scalar", "dim", "push mean", "push p99", "push worst", "sample mean", "sample p99",
                      "sample worst", "targets"], rows, "lllrrrrrrc"))
    return "\n".join(out) + "\n"


def peers_table(rows: list[dict], lang: str) -> str:
    ours = {r["variant"]: r for r in rows if r["impl"] == "threepoint"}
    out = []
    for r in rows:
        o = ours.get(r["variant"])
        mine = r["impl"] == "threepoint"
        agree = "(ours)" if mine else (f"{r['max_rel_diff']:.1e} " + ("ok" if r["agrees"] else "**DIFFERS**"))
        out.append([r["impl"], r["variant"], g(r["build_ms"]), g(r["eval_ms"]),
                    g(r["eval_ms"] * 1e6 / r["samples"]), g(r["total_ms"]),
                    "1" if mine else (f"{r['eval_ms'] / o['eval_ms']:.1f}x" if o else "-"),
                    "1" if mine else (f"{r['total_ms'] / o['total_ms']:.1f}x" if o else "-"), agree])
        if mine and r.get("one_thread_eval_ms"):  # the same call on one thread, for comparison
            e1 = r["one_thread_eval_ms"]
            out.append(["threepoint, `workers=1`", r["variant"], g(r["build_ms"]), g(e1), g(e1 * 1e6 / r["samples"]),
                        g(r["build_ms"] + e1), f"{e1 / r['eval_ms']:.1f}x", "-", "(ours, the same values)"])
    return table(["implementation", "variant", "build ms", "sample ms", "sample ns/point", "build + sample ms",
                  f"time / ours ({lang}), sampling", "time / ours, build + sample", "agreement with ours"], out,
                 "llrrrrrrl")


def section_peers(py: list[dict], js: list[dict]) -> str:
    w = one(py, "workload") or one(js, "workload")
    if not w:
        return "Not run.\n"
    out = [f"The same {w['points']:,} control points for every implementation (numpy, seed {w.get('seed', '-')}, "
           f"uniform in [-100, 100]^3, float64; written once to a raw file that Node and the C++ benchmark read), "
           f"{w['per_segment']} points per segment at w = i/{w['per_segment']} plus the end point: "
           f"{w['samples']:,} points of {w['dim']} doubles. Catmull-Rom uniform (alpha = 0.5, tension 0.5 in "
           "three.js terms) and centripetal (beta = 0.5), both ends extended (P_-1 = 2 P_0 - P_1, which three.js "
           "and curve-interpolator do too and which scipy and splines get as explicit end tangents), so every "
           "segment is compared, to 1e-9 of the coordinate scale. *build* is everything from the points to an "
           "object that can be sampled (our segments; numpy tangents + `CubicHermiteSpline`; `splines.CatmullRom`; "
           "an array of `Vector3` + `CatmullRomCurve3`; `CurveInterpolator`), *sample* writes every point into "
           "an array (the peers' parameter arrays are built inside *sample*; curve-interpolator's per-segment "
           "coefficient cache is warm). The ratio is the peer's time over ours in the same language; the targets "
           "are judged on sampling, the regime of the issue (\"segments prepared once, then sampled\"). "
           "Best of several runs (splines: one run, it takes seconds); in Node each implementation is warmed "
           "up until its time stops improving, and each timed phase starts with a full garbage collection, "
           "so that none pays for the garbage of another.", "", "### Python", ""]
    p = kind(py, "peer")
    if p:
        out += [peers_table(p, "Python"), ""]
        notes = {r["impl"]: r["note"] for r in p if r.get("note")}
        out += [f"* {k}: {v}" for k, v in notes.items()] + [""]
    vs = kind(py, "python_vs_cpp")
    if vs:
        out += ["Python against the C++ batch sampler on the same points (`threepoint_bench --sample-only`, built "
                "with the benchmark's flags). The C++ sampler writes into a reused buffer, so the same work in "
                "Python is `sample(out=buf)`; the target is judged on it. `sample()`, which returns a new array, "
                "is shown beside it, as is C++ sampling into a new uninitialised buffer each time (for large "
                "outputs the fresh pages cost more than the sampling):", ""]
        out.append(table(["workload", "variant", "control points", "threads", "Python call", "Python ns/point",
                          "Python sample(), new array", "C++ ns/point", "C++, new buffer", "Python / C++",
                          "target (<= 1.5x)"],
                         [[r["workload"], r["variant"], f"{r['points']:,}", threads(r),
                           f"`{r.get('python_call', 'sample()')}`",
                           g(r["python_ns_per_point"]), g(r.get("python_new_array_ns_per_point")),
                           g(r["cpp_ns_per_point"]), g(r["cpp_fresh_buffer_ns_per_point"]), f"{r['ratio']:.2f}x",
                           status(r["met"])] for r in vs], "llrllrrrrrc"))
        out.append("")
    j = kind(js, "peer")
    if j:
        out += ["### TypeScript / JavaScript (Node)", "", peers_table(j, "TS"), ""]
        notes = {r["impl"]: r["note"] for r in j if r.get("note")}
        out += [f"* {k}: {v}" for k, v in notes.items()]
        limits = [r for r in js if r.get("kind") in ("js_store_limit", "js_store_limit_point", "js_fill_limit")]
        ours = [r for r in j if r["impl"] == "threepoint"]
        if limits and ours:
            best = min(r["eval_ms"] * 1e6 / r["samples"] for r in ours)
            out += ["", "What the JavaScript side can reach: the same number of doubles written into the same "
                    "Float64Array with nothing to compute, in the same run. `fill` is V8's builtin, with no checks per "
                    "element; the loops pay V8's checks on every element access, as ours does.", ""]
            out.append(table(["loop", "ns/point", "GB/s", "ours (fastest variant) / this"],
                             [[f"`{r['loop']}`", g(r["ns_per_point"]), g(r["gb_per_s"]), f"{best / r['ns_per_point']:.2f}"]
                              for r in limits], "lrrr"))
    return "\n".join(out) + "\n"


def section_growth(cpp: list[dict]) -> str:
    growth = kind(cpp, "growth")
    if not growth:
        return "Not run.\n"
    out = ["Recursive TPS, double 3-D, 10 points per segment, `curve::sample` into a reused buffer. The working "
           "set is the output (240 bytes per segment) plus the segments read. Time per point is flat while the "
           "working set stays in one level of the memory hierarchy and steps up when it leaves a cache "
           f"(this machine: {caches()}).", ""]
    rows = []
    for r in growth:
        samples = (r["points"] - 1) * 10 + 1
        rows.append([f"{r['points']:,}", f"{samples:,}", g(r["ns_per_point"]), g(r["ns_per_point"] * samples / 1e6),
                     f"{samples * 24 / 1e6:,.1f}"])
    out.append(table(["control points", "samples", "ns/point", "ms", "output MB"], rows))
    big = beyond_l2(growth)
    out += ["", f"Log-log slope of time against the number of points: {growth_slope(big):.2f} from "
            f"{big[0]['points']:,} to {big[-1]['points']:,} control points, where the output exceeds a core's L2 cache "
            f"({l2_bytes() // 1024:,} KiB); {growth_slope(growth):.2f} over all sizes (1 is linear)."]
    return "\n".join(out) + "\n"


def headline(cpp: list[dict], py: list[dict], js: list[dict]) -> list[str]:
    lines = []
    t1 = {(r["scalar"], r["dim"], r["method"]): r for r in kind(cpp, "table1")}
    if t1:
        r = t1[("double", 3, "recursive TPS")]["ratio_to_centripetal_cr"]
        u = t1[("double", 3, "uniform TPS")]["ns_per_point"] / t1[("double", 3, "uniform CR")]["ns_per_point"]
        e = t1[("double", 3, "recursive TPS")].get("ratio_to_centripetal_cr_intervals")
        lines.append(f"One-shot evaluation (Table 1, double 3-D): recursive TPS takes {100 * r:.0f}% of the time of "
                     f"centripetal CR (paper: 35%)" + (f", {100 * e:.0f}% of centripetal CR from its three knot intervals"
                                                       if e else "") + f"; uniform TPS {100 * u:.0f}% of uniform CR.")
    batch = {(r["scalar"], r["dim"]): r for r in kind(cpp, "batch")}
    if ("double", 3) in batch:
        b = batch[("double", 3)]
        lines.append(f"Batch sampling (double 3-D, 100 M points): {g(b['stored_ns_per_point'])} ns per point stored, "
                     f"{g(b['stored_gbps'])} GB/s, {100 * b['fraction']:.0f}% of the streaming-store bandwidth "
                     f"({g(b['stream_store_gbps'])} GB/s)" + (
                         f"; on {b['threads']} threads (`sample_parallel`) {g(b['parallel_ns_per_point'])} ns per point, "
                         f"{g(b['parallel_gbps'])} GB/s." if b.get("parallel_ns_per_point") else "."))
    stream = kind(cpp, "stream")
    if stream:
        lines.append(f"Stream: sample p99 at most {g(max(r['sample_p99'] for r in stream))} ns, push p99 at most "
                     f"{g(max(r['push_p99'] for r in stream))} ns.")
    pp, jp = peer_rows(py), peer_rows(js)
    v = "centripetal CR"
    if ("scipy", v) in pp:
        lines.append(f"Python, centripetal CR: `sample()` {pp[('scipy', v)]['eval_ms'] / pp[('threepoint', v)]['eval_ms']:.1f}x "
                     f"faster than scipy and {pp[('splines', v)]['eval_ms'] / pp[('threepoint', v)]['eval_ms']:.0f}x "
                     "faster than splines.")
    if ("three.js", v) in jp:
        lines.append(f"TypeScript, centripetal CR: sampling {jp[('three.js', v)]['eval_ms'] / jp[('threepoint', v)]['eval_ms']:.1f}x "
                     f"faster than three.js and {jp[('curve-interpolator', v)]['eval_ms'] / jp[('threepoint', v)]['eval_ms']:.1f}x "
                     "faster than curve-interpolator.")
    return lines


def write_md(path: Path, cpp, py, js, targets: Targets, args, png: Path) -> None:
    machine = one(cpp, "machine")
    pym, jsm = one(py, "python_machine"), one(js, "js_machine")
    mem = read_first("/proc/meminfo", "MemTotal")
    try:
        mem = f"{int(mem.split()[0]) / 1024 / 1024:.0f} GiB"
    except (ValueError, IndexError):
        pass
    met, judged = targets.summary()
    quick = machine.get("quick", False)
    cpp_file = args.results / "cpp.json"  # the run's date: when the C++ figures were written
    when = dt.datetime.fromtimestamp(cpp_file.stat().st_mtime).astimezone().strftime("%Y-%m-%d %H:%M %Z")
    ver = [f"threepoint {pym.get('threepoint') or jsm.get('threepoint') or '-'}"]
    if pym:
        ver += [f"Python {pym['python']}", f"numpy {pym['numpy']}", f"scipy {pym['scipy']}", f"splines {pym['splines']}"]
    if jsm:
        ver += [f"Node {jsm['node']}", f"three {jsm['three']}", f"curve-interpolator {jsm['curve-interpolator']}"]
    rel_png = os.path.relpath(png, path.parent)
    parts = [
        "# Benchmarks",
        "",
        f"Written by `bench/report.py` from one run of `bench/run.sh`{' --quick' if quick else ''} (`make bench`) "
        f"on {when}, commit {git_commit()}. Do not edit by hand: rerun `make bench`. The figures of this run are in "
        "`bench/results/*.json`. Timings on a shared 2-core virtual machine vary between runs, by some 10%, "
        "and by up to twice when the host is busy (a whole distribution shifts for seconds); every target "
        "below but the stream's is a ratio measured within this one run, so that it depends less on that.",
        "",
        f"![benchmarks]({rel_png})",
        "",
        "## Summary",
        "",
        *[f"* {x}" for x in headline(cpp, py, js)],
        f"* Targets met: {met} of {judged}.",
        "",
        "## Machine",
        "",
        table(["", ""], [
            ["CPU", f"{machine.get('cpu', 'unknown')}, {os.cpu_count()} cores"],
            ["caches", caches()],
            ["memory", mem],
            ["system", platform.platform()],
            ["C++ compiler and flags", f"{machine.get('compiler', '-')}, `{machine.get('flags', '-')}` (bench/CMakeLists.txt)"],
            ["Python extension", "built by `pip install .` (scikit-build-core, Release, flags of python/CMakeLists.txt)"],
            ["versions", ", ".join(ver)],
            ["load average at start", args.load or "-"],
            ["duration of the run", f"{int(args.elapsed)} s" if args.elapsed else "-"],
        ], "ll"),
        "",
        "## Targets",
        "",
        targets.markdown(),
        "",
        "## 1. Table 1 reproduced: one-shot evaluation",
        "",
        section_table1(cpp, machine),
        "## 2. Batch sampling against the streaming-store bandwidth",
        "",
        section_batch(cpp, py),
        "## 3. Streaming: ns per push and per sample",
        "",
        section_stream(cpp, machine),
        "## 4. Peers: the libraries users would otherwise pick",
        "",
        section_peers(py, js),
        "## 5. Growth with the number of control points",
        "",
        section_growth(cpp),
        "## Reproducing",
        "",
        "`make bench` (or `bench/run.sh`) builds the C++ benchmark, installs the peers from the package "
        "registries (bench/requirements.txt into .venv, bench/js/package-lock.json with `npm ci`), runs the three "
        "languages and writes this page and its chart. `make bench-quick` (`bench/run.sh --quick`) runs a small "
        "workload in under a minute and writes to build/bench-quick/ instead. Single parts: "
        "`build/bench/threepoint_bench [--quick] [--json FILE]`, `.venv/bin/python bench/peers.py [--quick]`, "
        "`node --expose-gc bench/js/peers.mjs [--quick]` (after peers.py has written the points).",
        "",
    ]
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(parts))


# ---- the chart -------------------------------------------------------------------------------
def write_png(path: Path, cpp, py, js) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(2, 2, figsize=(13, 9))
    # (a) Table 1
    a = ax[0][0]
    t1 = {(r["scalar"], r["dim"], r["method"]): r for r in kind(cpp, "table1")}
    series = [("paper", [PAPER_PERCENT.get(m, 0) for m in METHODS])]  # the intervals' row: not in the paper
    methods = measured_methods(t1)
    series = [(label, [v for m, v in zip(METHODS, vals) if m in methods]) for label, vals in series]
    series += [(f"{s} {d}-D", [100 * t1[(s, d, m)]["ratio_to_centripetal_cr"] for m in methods])
               for s, d in CONFIGS if (s, d, "uniform CR") in t1]
    width = 0.8 / len(series)
    for i, (label, vals) in enumerate(series):
        a.bar([k + (i - (len(series) - 1) / 2) * width for k in range(len(methods))], vals, width, label=label,
              color="0.3" if label == "paper" else None)
    a.axhline(35, color="k", lw=0.6, ls=":")
    a.set_xticks(range(len(methods)), [m.replace(" (", "\n(") for m in methods], fontsize=8)
    a.set_ylabel("time, % of centripetal CR")
    a.set_title("Table 1: one-shot evaluation")
    a.legend(fontsize=8)
    # (b) batch vs streaming stores
    a = ax[0][1]
    batch = kind(cpp, "batch")
    if batch:
        xs = range(len(batch))
        a.bar([x - 0.2 for x in xs], [r["stream_store_gbps"] for r in batch], 0.4, label="streaming store", color="0.6")
        a.bar([x + 0.2 for x in xs], [r["stored_gbps"] for r in batch], 0.4, label="sampler, stored")
        for x, r in zip(xs, batch):
            a.text(x + 0.2, r["stored_gbps"], f"{100 * r['fraction']:.0f}%", ha="center", va="bottom", fontsize=8)
            a.plot([x - 0.4, x + 0.4], [0.8 * r["stream_store_gbps"]] * 2, color="k", lw=0.8, ls="--")
        a.set_xticks(list(xs), [f"{r['scalar']} {r['dim']}-D" for r in batch])
        a.set_ylabel("GB/s written")
        a.set_title("Batch sampling vs streaming-store bandwidth (dashed: 80%)")
        a.legend(fontsize=8)
    # (c) peers
    a = ax[1][0]
    rows = [("Python", r) for r in kind(py, "peer")] + [("TS", r) for r in kind(js, "peer")]
    rows = [(l, r) for l, r in rows if r["variant"] in CR_VARIANTS]
    if rows:
        labels = [f"{l}: {r['impl']}, {r['variant']}" for l, r in rows]
        vals = [r["eval_ms"] * 1e6 / r["samples"] for _, r in rows]
        colors = ["C0" if r["impl"] == "threepoint" else "C1" for _, r in rows]
        a.barh(range(len(rows)), vals, color=colors)
        for y, v in enumerate(vals):
            a.text(v, y, f" {g(v)}", va="center", fontsize=7)
        a.set_yticks(range(len(rows)), labels, fontsize=7)
        a.invert_yaxis()
        a.set_xscale("log")
        a.set_xlim(right=max(vals) * 4)
        a.set_xlabel("ns per sampled point (log; blue: threepoint)")
        w = one(py, "workload") or one(js, "workload")
        a.set_title(f"Peers: {w.get('points', 0):,} points x {w.get('per_segment', 0)}, 3-D double, sampling")
    # (d) growth
    a = ax[1][1]
    growth = kind(cpp, "growth")
    if growth:
        n = [r["points"] for r in growth]
        ms = [r["ns_per_point"] * ((r["points"] - 1) * 10 + 1) / 1e6 for r in growth]
        a.loglog(n, ms, "o-", label="batch sampling, 10 per segment")
        a.loglog(n, [ms[-1] * x / n[-1] for x in n], "k:", lw=0.8, label="linear through the last point")
        a.set_xlabel("control points")
        a.set_ylabel("ms")
        a.set_title(f"Growth (double 3-D), slope {growth_slope(beyond_l2(growth)):.2f} beyond L2")
        a.legend(fontsize=8)
    machine = one(cpp, "machine")
    fig.suptitle(f"threepoint benchmarks: {machine.get('cpu', '')}, {machine.get('compiler', '')} "
                 f"{machine.get('flags', '')}{' (quick)' if machine.get('quick') else ''}", fontsize=11)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main() -> int:
    ap = argparse.ArgumentParser(description="Write docs/benchmarks.md and its chart from bench/results/*.json")
    ap.add_argument("--results", type=Path, default=ROOT / "bench/results")
    ap.add_argument("--md", type=Path, default=ROOT / "docs/benchmarks.md")
    ap.add_argument("--png", type=Path, default=ROOT / "docs/img/benchmarks.png")
    ap.add_argument("--load", default="", help="load average when the run started")
    ap.add_argument("--elapsed", type=float, default=0, help="seconds the run took")
    args = ap.parse_args()
    cpp, py, js = (load(args.results / f) for f in ("cpp.json", "python.json", "js.json"))
    if not cpp:
        print(f"report: no {args.results / 'cpp.json'}", file=sys.stderr)
        return 1
    targets = judge(cpp, py, js)
    write_md(args.md, cpp, py, js, targets, args, args.png)
    write_png(args.png, cpp, py, js)
    print("targets:")
    for name, measured, ok in targets.rows:
        print(f"  {'MET    ' if ok else 'NOT MET' if ok is not None else 'n/a    '}  {name}: {measured}")
    met, judged = targets.summary()
    print(f"  {met} of {judged} met")
    print(f"report written to {os.path.relpath(args.md)} and {os.path.relpath(args.png)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
