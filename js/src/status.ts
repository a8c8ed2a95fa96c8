// Errors: a status code for the real-time paths, an exception for construction (status.hpp).

// Returned by every real-time call (no exceptions there). The values are the C++ to_string names,
// so they compare directly with the status names in tests/vectors/errors.json.
export const Status = {
  ok: 'ok',
  tooFewPoints: 'too_few_points', // fewer than 2 control points (or an empty stream)
  notFinite: 'not_finite', // NaN or infinity in a point, time, tangent or parameter
  sizeMismatch: 'size_mismatch', // wrong dimension, wrong array length, too small an output buffer
  badParameter: 'bad_parameter', // beta < 0, a knot interval that overflows or underflows, perSegment == 0 ...
  notIncreasing: 'not_increasing', // timestamps that do not increase strictly
  outOfDomain: 'out_of_domain', // a parameter outside [k_0, k_{n-1}] or outside the current segment
  notReady: 'not_ready', // a stream that has no segment to sample yet
  historyFull: 'history_full', // a stream would have to drop a segment its clock has not passed yet
} as const;

export type Status = (typeof Status)[keyof typeof Status];

export function toString(s: Status): string {
  return s;
}

// Thrown at construction (and by the throwing variants of the real-time calls). `message` names
// the argument and the problem; `code` is the matching status. A RangeError, so that
// `instanceof RangeError` holds as well.
export class InvalidInput extends RangeError {
  readonly code: Status;
  constructor(code: Status, message: string) {
    super(message);
    this.name = 'InvalidInput';
    this.code = code;
  }
}
