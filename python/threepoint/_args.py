"""Argument handling shared by the curve and stream classes: conversion to numpy, named errors.

Nothing here computes a curve; it only turns Python arguments into the arrays the C++ core reads.
"""

from __future__ import annotations

import operator
from typing import Any

import numpy as np

FLOAT_DTYPES = (np.dtype(np.float64), np.dtype(np.float32))


def as_float_array(value: Any, name: str) -> np.ndarray:
    """`value` as a float64 or float32 array; integers become float64; anything else is a TypeError."""
    try:
        a = np.asarray(value)
    except ValueError as e:  # ragged nested lists
        raise ValueError(f"{name}: cannot be read as an array ({e})") from None
    if a.dtype.kind in "iu":
        return a.astype(np.float64)
    if a.dtype.kind == "f" and not a.dtype.isnative:  # byte-swapped float32/float64: the same numbers
        a = a.astype(a.dtype.newbyteorder("="))
    if a.dtype not in FLOAT_DTYPES:
        raise TypeError(f"{name}: dtype {a.dtype} is not supported; pass float64 or float32")
    return a


def as_points(value: Any, name: str = "points") -> np.ndarray:
    """Control points: shape (n, dim), float64 or float32 (non-contiguous input is fine)."""
    a = as_float_array(value, name)
    if a.ndim != 2:
        raise ValueError(f"{name}: expected a 2-D array of shape (n, dim), got shape {a.shape}")
    return a


def as_values(value: Any, name: str) -> np.ndarray:
    """A number or a 1-D array of numbers (alpha, beta, times) as a float64 1-D array."""
    if isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{name}: must be a number or a 1-D array of numbers, got {value!r}")
    try:
        a = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise TypeError(f"{name}: must be a number or a 1-D array of numbers, got {value!r}") from None
    if a.ndim == 0:
        return a.reshape(1)
    if a.ndim != 1:
        raise ValueError(f"{name}: expected a number or a 1-D array, got shape {a.shape}")
    return a


def as_vector(value: Any, name: str, dim: int) -> np.ndarray:
    """One point or tangent of `dim` coordinates."""
    a = as_float_array(value, name)
    if a.shape != (dim,):
        raise ValueError(f"{name}: expected shape ({dim},), got {a.shape}")
    return a


def as_index(value: Any, name: str, lo: int | None = None, hi: int | None = None, rule: str | None = None) -> int:
    """An integer, within [lo, hi] when they are given (else a ValueError: `rule`, or the bound it breaks)."""
    if isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{name}: must be an integer, got {value!r}")
    try:
        v = operator.index(value)
    except TypeError:
        raise TypeError(f"{name}: must be an integer, got {value!r}") from None
    if lo is not None and v < lo:
        raise ValueError(f"{name}: {rule or f'must be at least {lo}'}, got {v}")
    if hi is not None and v > hi:
        raise ValueError(f"{name}: {rule or f'must be at most {hi}'}, got {v}")
    return v


def as_number(value: Any, name: str) -> float:
    if isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{name}: must be a number, got {value!r}")
    try:
        return float(value)
    except (TypeError, ValueError):
        raise TypeError(f"{name}: must be a number, got {value!r}") from None


def end_condition(spec: Any, name: str, dim: int) -> tuple[str, np.ndarray | None]:
    """'extend', 'zero' or a tangent vector (derivative with respect to the curve parameter)."""
    if spec is None:
        return "extend", None
    if isinstance(spec, str):
        if spec not in ("extend", "zero"):
            raise ValueError(f"{name}: must be 'extend', 'zero' or a tangent vector, got {spec!r}")
        return spec, None
    return "tangent", as_vector(spec, name, dim)


def knot_rule(alpha: Any, beta: Any, times: Any) -> tuple[str, str | None]:
    """Which of alpha (uniform knots), beta (power knots) and times was given; at most one may be."""
    given = [n for n, v in (("alpha", alpha), ("beta", beta), ("times", times)) if v is not None]
    if len(given) > 1:
        raise ValueError(f"give at most one of alpha, beta and times, got {' and '.join(given)}")
    if not given:
        return "uniform", None
    return {"alpha": "uniform", "beta": "power", "times": "times"}[given[0]], given[0]


def method_name(method: str) -> str:
    """'tps' / 'three_point' or 'catmull_rom' / 'cr' to the core's name."""
    names = {"tps": "tps", "three_point": "tps", "catmull_rom": "catmull_rom", "cr": "catmull_rom"}
    if not isinstance(method, str) or method not in names:
        raise ValueError(f"method: must be 'tps' or 'catmull_rom' (or 'three_point', 'cr'), got {method!r}")
    return names[method]


def t_array(t: Any) -> np.ndarray:
    """Parameter values: a number or an array of any shape, float64/float32 (integers become float64)."""
    return as_float_array(t, "t")
