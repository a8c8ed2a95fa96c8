// Knot rules: the parameter length h_j of each segment (knot_rules.hpp; docs/math.md, "Knot rules").
import { norm, type PointLike } from './point.js';
import { Status } from './status.js';

export type KnotRule =
  | 'uniform' // h = 1: paper sect. 2, eq. (1)-(3)
  | 'power' // h = |D|^beta: paper eq. (7) (beta 0.5 centripetal, 1 chordal)
  | 'times'; // h = t_{j+1} - t_j: ERRATA D

// The out-parameter of the interval functions (C++: T& h), reused so that nothing allocates.
export interface Interval {
  h: number;
}

// s_j = ||D_{j+1,j}||^beta (eq. 7). Returns badParameter when the interval overflows, or
// underflows to zero although the points differ (a curve would then jump); h == 0 for coincident
// points with beta > 0 means "skipped segment" (docs/math.md, ERRATA E).
const MIN_NORMAL = 2.2250738585072014e-308; // Number.MIN_VALUE is the subnormal minimum

export function powerInterval(d: PointLike, dim: number, beta: number, out: Interval): Status {
  const len = norm(d, dim);
  if (beta === 0) {
    out.h = 1; // beta = 0: the uniform parameterisation (paper sect. 3)
  } else if (beta === 1) {
    out.h = len;
  } else if (beta === 0.5) {
    out.h = Math.sqrt(len);
  } else {
    out.h = Math.pow(len, beta);
  }
  if (!Number.isFinite(out.h)) return Status.badParameter;
  // a positive length whose interval is zero or subnormal: 1/h would overflow
  if (len > 0 && !(out.h >= MIN_NORMAL)) return Status.badParameter;
  return Status.ok;
}

// h_j = t_{j+1} - t_j (ERRATA D). Times must be finite and increase strictly.
export function timeInterval(t0: number, t1: number, out: Interval): Status {
  if (!Number.isFinite(t0) || !Number.isFinite(t1)) return Status.notFinite;
  out.h = t1 - t0;
  if (!(out.h > 0)) return Status.notIncreasing;
  if (!Number.isFinite(out.h)) return Status.badParameter;
  return Status.ok;
}
