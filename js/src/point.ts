// The point type used inside the library (point.hpp): a Float64Array of `dim` coordinates.
// Every operation writes into an `out` argument, so nothing on a hot path allocates. `out` may be
// one of the inputs (the loops read coordinate i before they write it).

export type Point = Float64Array;

// Anything the public API accepts as one point: number[], Float64Array, ...
export type PointLike = ArrayLike<number>;

export function zero(dim: number): Point {
  return new Float64Array(dim);
}

export function setZero(out: Point): Point {
  out.fill(0);
  return out;
}

export function copy(a: PointLike, out: Point): Point {
  for (let i = 0; i < out.length; ++i) out[i] = a[i]!;
  return out;
}

export function add(a: PointLike, b: PointLike, out: Point): Point {
  for (let i = 0; i < out.length; ++i) out[i] = a[i]! + b[i]!;
  return out;
}

export function sub(a: PointLike, b: PointLike, out: Point): Point {
  for (let i = 0; i < out.length; ++i) out[i] = a[i]! - b[i]!;
  return out;
}

// s * a (operator*(T, point) in C++)
export function scale(s: number, a: PointLike, out: Point): Point {
  for (let i = 0; i < out.length; ++i) out[i] = s * a[i]!;
  return out;
}

export function equal(a: PointLike, b: PointLike, dim: number): boolean {
  for (let i = 0; i < dim; ++i) if (!(a[i] === b[i])) return false;
  return true;
}

export function dot(a: PointLike, b: PointLike, dim: number): number {
  let s = 0;
  for (let i = 0; i < dim; ++i) s += a[i]! * b[i]!;
  return s;
}

export function allFinite(a: PointLike, dim: number): boolean {
  for (let i = 0; i < dim; ++i) if (!Number.isFinite(a[i])) return false;
  return true;
}

export function maxAbs(a: PointLike, dim: number): number {
  let m = 0;
  for (let i = 0; i < dim; ++i) {
    const x = a[i]! < 0 ? -a[i]! : a[i]!;
    if (x > m) m = x;
  }
  return m;
}

// The smallest normal double (C++ std::numeric_limits<double>::min()).
export const DBL_MIN = 2.2250738585072014e-308;

// A number written into an object rather than returned: V8 boxes a double (a heap allocation)
// that a call it does not inline returns or receives, but not one it stores in place into a field.
// A class, not an object literal: V8 stores a double in place only while every object sharing the
// field's map keeps a number there, and a literal { value } shares its map with every other such
// literal in the program (a property descriptor, say).
export class NumberOut {
  value = 0;
}

// Euclidean length. The plain sqrt(sum x^2) when the sum is a normal, finite number (the
// common case, one branch); otherwise scaled by the largest coordinate so that neither tiny nor
// huge coordinates underflow or overflow in the squares.
export function norm(a: PointLike, dim: number): number {
  return normTo(a, dim, normOut).value;
}
const normOut = new NumberOut();

// norm(a, dim) into out.value, allocating nothing whether or not it is inlined (dot and maxAbs
// written out, since they return doubles).
export function normTo(a: PointLike, dim: number, out: NumberOut): NumberOut {
  let s2 = 0; // dot(a, a, dim)
  for (let i = 0; i < dim; ++i) s2 += a[i]! * a[i]!;
  if (s2 >= DBL_MIN && s2 <= Number.MAX_VALUE) {
    out.value = Math.sqrt(s2);
    return out;
  }
  if (s2 !== s2) { // a NaN coordinate (maxAbs would pass over it)
    out.value = s2;
    return out;
  }
  let m = 0; // maxAbs(a, dim)
  for (let i = 0; i < dim; ++i) {
    const x = a[i]! < 0 ? -a[i]! : a[i]!;
    if (x > m) m = x;
  }
  if (!(m > 0) || !Number.isFinite(m)) {
    out.value = m;
    return out;
  }
  let s = 0;
  for (let i = 0; i < dim; ++i) {
    const x = a[i]! / m;
    s += x * x;
  }
  out.value = m * Math.sqrt(s);
  return out;
}
