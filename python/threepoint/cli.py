"""The command line: ``threepoint demo``, ``threepoint interpolate``, ``threepoint stream``.

Run ``threepoint COMMAND --help`` for the options of each.
"""

from __future__ import annotations

import argparse
import csv
import io
import math
import os
import sys
from pathlib import Path
from typing import IO, Sequence

import numpy as np

from . import __version__
from ._core import InvalidInput
from ._progress import Progress
from .curve import CatmullRomSpline, ThreePointSpline
from .stream import Stream


class CliError(Exception):
    """An error the user can fix; printed as 'threepoint: message' with exit status 2."""


# ---- shared option handling ---------------------------------------------------------------
def _add_curve_options(p: argparse.ArgumentParser, *, times_help: str) -> None:
    p.add_argument("--method", choices=("tps", "cr"), default="tps", help="Three-Point-Spline (default) or Catmull-Rom")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--alpha", type=float, help="uniform knots with this alpha (default: TPS 1, CR 0.5)")
    g.add_argument("--beta", type=float, help="recursive knots |D|^beta (0.5: centripetal CR)")
    g.add_argument("--time-column", metavar="NAME", help=times_help)
    p.add_argument("--columns", metavar="A,B,..", help="the coordinate columns (default: every column but the time)")
    p.add_argument("--dtype", choices=("float64", "float32"), default="float64", help="scalar type (default float64)")
    p.add_argument("--precision", type=_digits, default=10, help="significant digits written, 1 to 40 (default 10)")


def _digits(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        v = 0
    if not 1 <= v <= 40:
        raise argparse.ArgumentTypeError(f"must be 1 to 40 significant digits, got {text!r}")
    return v


def _knot_kwargs(args) -> dict:
    if args.alpha is not None:
        return {"alpha": args.alpha}
    if args.beta is not None:
        return {"beta": args.beta}
    return {}


def _open_in(path: str) -> IO[str]:
    if path == "-":
        return sys.stdin
    try:
        return open(path, newline="", encoding="utf-8-sig")  # a byte-order mark is not part of the header
    except OSError as e:
        raise CliError(f"cannot read {path}: {e.strerror}") from None


def _not_text(where: str, e: UnicodeDecodeError) -> CliError:
    return CliError(f"{where}: not UTF-8 text (byte 0x{e.object[e.start]:02x} at offset {e.start} of a block)")


def _open_out(path: str) -> IO[str]:
    if path == "-":
        return sys.stdout
    try:
        return open(path, "w", newline="")
    except OSError as e:
        raise CliError(f"cannot write {path}: {e.strerror}") from None


def _split(line: str) -> list[str]:
    """Comma-separated (with CSV quoting) or whitespace-separated fields."""
    if "," in line:
        return [f.strip() for f in next(csv.reader([line]))]
    return line.split()


def _is_number(s: str) -> bool:
    try:
        float(s)
        return True
    except ValueError:
        return False


class Columns:
    """Which fields are coordinates and which one is the time, from the header and the options."""

    def __init__(self, header: list[str] | None, width: int, columns: str | None, time_column: str | None, where: str):
        names = header if header is not None else [f"x{i}" for i in range(width)]
        self.time: int | None = None
        if time_column is not None:
            if time_column in names:
                self.time = names.index(time_column)
            elif time_column.isdigit() and int(time_column) < width:
                self.time = int(time_column)
            else:
                raise CliError(f"{where}: no column {time_column!r} for --time-column (columns: {', '.join(names)})")
        if columns is not None:
            wanted = [c.strip() for c in columns.split(",") if c.strip()]
            missing = [c for c in wanted if c not in names]
            if missing:
                raise CliError(f"{where}: no column {missing[0]!r} for --columns (columns: {', '.join(names)})")
            self.coords = [names.index(c) for c in wanted]
        else:
            self.coords = [i for i in range(len(names)) if i != self.time]
        if not 1 <= len(self.coords) <= 4:
            raise CliError(
                f"{where}: {len(self.coords)} coordinate columns; threepoint takes 1 to 4 (choose them with --columns)"
            )
        self.width = len(names)
        self.names = [names[i] for i in self.coords]
        # the parameter column of the output; without a time column, "t" unless a coordinate has that name
        self.time_name = names[self.time] if self.time is not None else "t"
        while self.time is None and self.time_name in self.names:
            self.time_name += "_"


def _read_table(f: IO[str], where: str, args, progress: Progress) -> tuple[Columns, np.ndarray, np.ndarray | None]:
    """A CSV with a header line: the coordinate columns (n, dim) and the time column, if any."""
    cols: Columns | None = None
    rows: list[list[float]] = []
    for lineno, line in enumerate(f, 1):
        text = line.lstrip("\ufeff").strip() if lineno == 1 else line.strip()
        if not text or text.startswith("#"):
            continue
        fields = _split(text)
        if cols is None:
            if all(_is_number(x) for x in fields):
                raise CliError(f"{where}:{lineno}: expected a header line with the column names, got numbers")
            cols = Columns(fields, len(fields), args.columns, args.time_column, where)
            continue
        if len(fields) != cols.width:
            raise CliError(f"{where}:{lineno}: expected {cols.width} values, got {len(fields)}")
        try:
            rows.append([float(x) for x in fields])
        except ValueError:
            bad = next(x for x in fields if not _is_number(x))
            raise CliError(f"{where}:{lineno}: {bad!r} is not a number") from None
        if len(rows) % 4096 == 0:
            progress.update(len(rows), f"reading {len(rows)} rows")
    if cols is None:
        raise CliError(f"{where}: no header line and no data")
    data = np.array(rows, dtype=np.float64).reshape(len(rows), cols.width)
    times = data[:, cols.time] if cols.time is not None else None
    return cols, data[:, cols.coords], times


def _write_rows(out: IO[str], header: list[str], table: np.ndarray, precision: int, progress: Progress) -> None:
    out.write(",".join(header) + "\n")
    fmt = f"%.{precision}g"
    chunk = 8192
    for i in range(0, table.shape[0], chunk):
        buf = io.StringIO()
        np.savetxt(buf, table[i : i + chunk], fmt=fmt, delimiter=",")
        out.write(buf.getvalue())
        progress.update(min(i + chunk, table.shape[0]) / max(table.shape[0], 1), "writing")
    out.flush()


# ---- threepoint interpolate -------------------------------------------------------------------
def cmd_interpolate(args) -> int:
    # a bar on stderr while the samples go to a file (not when they go to the terminal themselves)
    progress = Progress(enabled=sys.stdout.isatty() and args.output != "-", label="interpolate")
    where = "<stdin>" if args.input == "-" else args.input
    f = _open_in(args.input)
    try:
        cols, points, times = _read_table(f, where, args, progress)
    except UnicodeDecodeError as e:
        raise _not_text(where, e) from None
    finally:
        if f is not sys.stdin:
            f.close()
    if args.per_segment < 1:
        raise CliError(f"--per-segment: must be at least 1, got {args.per_segment}")
    kwargs = _knot_kwargs(args)
    if times is not None:
        kwargs = {"times": times}
    cls = ThreePointSpline if args.method == "tps" else CatmullRomSpline
    progress.update(0.4, "building")
    try:
        curve = cls(points.astype(args.dtype), **kwargs)
    except InvalidInput as e:
        raise CliError(f"{where}: {e}") from None
    progress.update(0.6, "sampling")
    t, xy = curve.sample(args.per_segment, return_t=True)
    table = np.column_stack([t.astype(np.float64), xy.astype(np.float64)])
    out = _open_out(args.output)
    try:
        _write_rows(out, [cols.time_name] + cols.names, table, args.precision, progress)
    finally:
        if out is not sys.stdout:
            out.close()
    if args.plot:
        _plot_interpolation(curve, args.plot)
    progress.done()
    if args.output != "-":
        print(f"wrote {table.shape[0]} samples of {curve.segment_count} segments to {args.output}")
    if args.plot:
        print(f"wrote {args.plot}", file=sys.stderr if args.output == "-" else sys.stdout)
    return 0


def _plot_interpolation(curve, path: str) -> None:
    try:
        from . import plot as tpplot

        plt = tpplot.require_matplotlib()
    except ImportError as e:
        raise CliError(f"--plot: {e}") from None
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.8))
    if curve.dim >= 2:
        tpplot.plot_chord_envelope(curve, axes[0])
    tpplot.plot_curve(curve, axes[0], color="#1f3fbf", label=f"{curve.method}, {curve.knot_rule} knots")
    tpplot.plot_control_points(curve.points, axes[0], label="control points")
    if curve.dim >= 2:
        axes[0].set_aspect("equal", adjustable="datalim")
    axes[0].legend(fontsize=8)
    axes[0].set_title("curve, control points and chord-deviation envelope")
    tpplot.plot_speed(curve, axes[1], color="#1f3fbf")
    axes[1].set_title("speed along the curve")
    fig.tight_layout()
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


# ---- threepoint stream ------------------------------------------------------------------------
def cmd_stream(args) -> int:
    if not (math.isfinite(args.rate) and args.rate > 0):
        raise CliError(f"--rate: must be a finite number > 0, got {args.rate}")
    out, err = sys.stdout, sys.stderr
    method = "tps" if args.method == "tps" else "catmull_rom"
    kwargs = _knot_kwargs(args)
    if args.time_column is not None:
        kwargs = {"times": True}
    cols: Columns | None = None
    s: Stream | None = None
    start: float | None = None
    next_k = 0
    fmt = f"%.{args.precision}g"

    def emit() -> None:
        # every sample t = start + k / rate that the stream knows for sure (t <= ready_until)
        nonlocal next_k
        last = int(np.floor((s.ready_until - start) * args.rate + 1e-9))
        if last < next_k:
            return
        t = start + np.arange(next_k, last + 1) / args.rate
        p = s.evaluate(t)
        buf = io.StringIO()
        np.savetxt(buf, np.column_stack([t, p.astype(np.float64)]), fmt=fmt, delimiter=",")
        out.write(buf.getvalue())
        out.flush()
        next_k = last + 1

    lineno = 0
    lines = iter(sys.stdin.readline, "")
    while True:
        try:
            line = next(lines)
        except StopIteration:
            break
        except UnicodeDecodeError as e:
            raise _not_text("<stdin>", e) from None
        lineno += 1
        text = line.lstrip("\ufeff").strip() if lineno == 1 else line.strip()
        if not text or text.startswith("#"):
            continue
        fields = _split(text)
        if cols is None:
            header = None if all(_is_number(x) for x in fields) else fields
            try:
                cols = Columns(header, len(fields), args.columns, args.time_column, "<stdin>")
            except CliError as e:
                raise CliError(f"line {lineno}: {e}") from None
            if args.time_column is not None and header is None and not args.time_column.isdigit():
                raise CliError(f"line {lineno}: --time-column {args.time_column} needs a header line")
            s = Stream(len(cols.coords), method=method, dtype=args.dtype, history=64, **kwargs)
            out.write(",".join([cols.time_name] + cols.names) + "\n")
            out.flush()
            if header is not None:
                continue
        if len(fields) != cols.width:
            print(f"threepoint stream: line {lineno}: expected {cols.width} values, got {len(fields)}", file=err, flush=True)
            continue
        try:
            values = [float(x) for x in fields]
        except ValueError:
            bad = next(x for x in fields if not _is_number(x))
            print(f"threepoint stream: line {lineno}: {bad!r} is not a number", file=err, flush=True)
            continue
        p = np.array([values[i] for i in cols.coords])
        try:
            if cols.time is not None:
                s.push(p, time=values[cols.time])
            else:
                s.push(p)
        except ValueError as e:
            print(f"threepoint stream: line {lineno}: {e}", file=err, flush=True)
            continue
        if start is None:
            start = s.domain_begin
        emit()
    if s is not None and start is not None:
        s.finish()  # CR: the last segment, with the 'extend' end condition
        emit()
    return 0


# ---- threepoint demo --------------------------------------------------------------------------
def _table(drawn) -> str:
    lines = [f"{'figure':<6}  {'curve':<40} {'seg':>3}  {'max chord deviation per segment':<48}  loop-free"]
    lines.append("-" * len(lines[0]))
    for d in drawn:
        dev = d.curve.max_chord_deviation()
        loop = d.curve.loop_free
        devs = " ".join(f"{x:.3f}" for x in dev)
        flags = "".join("y" if x else "n" for x in loop)
        lines.append(f"{d.figure:<6}  {d.label:<40} {d.curve.segment_count:>3}  {devs:<48}  {flags}")
    lines.append("(loop-free: y = a proof rules out a loop in that segment, docs/math.md sect. 3)")
    return "\n".join(lines)


def cmd_demo(args) -> int:
    from . import figures

    out = Path(args.out)
    print(f"threepoint {__version__}: the figures of Ogniewski's Three-Point-Splines paper on built-in points\n")
    try:
        from . import plot as tpplot

        tpplot.require_matplotlib()
    except ImportError as e:
        print(_table(figures.all_curves()))
        print(f"\nthreepoint demo: cannot draw the figures: {e}", file=sys.stderr)
        return 1
    progress = Progress(enabled=sys.stdout.isatty(), label="demo")
    drawn, written = [], []
    for i, (name, make) in enumerate(figures.FIGURES):
        progress.update(i / len(figures.FIGURES), name)
        path = out / name
        drawn += make(path)
        written.append(path)
    progress.done()
    print(_table(drawn))
    print("\nwrote:")
    for p in written:
        print(f"  {p}")
    return 0


# ---- main -------------------------------------------------------------------------------------
def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="threepoint",
        description="Three-Point-Splines and Catmull-Rom: the paper's figures, CSV interpolation, live streams.",
    )
    parser.add_argument("--version", action="version", version=f"threepoint {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    demo = sub.add_parser("demo", help="write the paper's figures 1, 2, 3, 5, 6 and print their bounds")
    demo.add_argument("--out", default="out", metavar="DIR", help="directory for the PNG files (default: out)")
    demo.set_defaults(run=cmd_demo)

    interp = sub.add_parser("interpolate", help="interpolate the points of a CSV file")
    interp.add_argument("input", metavar="IN.csv", help="CSV with a header line; - for stdin")
    interp.add_argument("-o", "--output", required=True, metavar="OUT.csv", help="samples as CSV; - for stdout")
    _add_curve_options(interp, times_help="timestamped knots from this column")
    interp.add_argument("--per-segment", type=int, default=10, metavar="N", help="samples per segment (default 10)")
    interp.add_argument("--plot", metavar="OUT.png", help="also draw the curve, its envelope and its speed")
    interp.set_defaults(run=cmd_interpolate)

    stream = sub.add_parser(
        "stream",
        help="interpolate points from stdin as they arrive (a Unix filter)",
        description="Reads points (optionally a header line, optionally a time column) from stdin one line at a "
        "time and writes samples t,coords to stdout as soon as they are final, flushing each batch. Bad lines "
        "are reported on stderr with their line number and skipped.",
    )
    _add_curve_options(stream, times_help="timestamps from this column (a name from the header, or an index)")
    stream.add_argument("--rate", type=float, default=10.0, metavar="HZ",
                        help="samples per unit of the curve parameter, per second for timestamps (default 10)")
    stream.set_defaults(run=cmd_stream)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return args.run(args)
    except CliError as e:
        print(f"threepoint {args.command}: {e}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # a consumer such as `head` closed the pipe: stop quietly
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 1
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":
    sys.exit(main())
