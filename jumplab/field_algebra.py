"""Arithmetic on components for the sample field's fused pass (:mod:`jumplab.field_kernel`).

A vector is a list of 3 components and a rotation a list of 9 (row by row); a component
is an array or, where it is the same for every sample, a float. Products and sums by
the float constants 0 and 1 are skipped, so a rotation about one axis costs only its
non-trivial entries (thesis section 3.6.1: the field's legs are a few dozen flops).
"""

from __future__ import annotations

import numpy as np


# Products and sums by the constants 0 and 1 (floats) are skipped; ``type(x) is float``
# tells a constant from an (N,) array. These run a few hundred times a block, so inline.
def _mul(a, b):
    if type(a) is float:
        if a == 0.0:
            return 0.0
        if a == 1.0:
            return b
    if type(b) is float:
        if b == 0.0:
            return 0.0
        if b == 1.0:
            return a
    return a * b


def _add(a, b):
    if type(a) is float and a == 0.0:
        return b
    if type(b) is float and b == 0.0:
        return a
    return a + b


def _sub(a, b):
    if type(b) is float and b == 0.0:
        return a
    if type(a) is float and a == 0.0:
        return -b
    return a - b


def _dot(a, b):
    """Left-to-right sum of the products of 3 components."""
    s = 0.0
    for x, y in zip(a, b):
        s = _add(s, _mul(x, y))
    return s


def _matmul(a, b):
    """Product of two rotations (lists of 9, row by row)."""
    return [_dot(a[3 * i : 3 * i + 3], b[j::3]) for i in range(3) for j in range(3)]


def _matvec(a, v):
    return [_dot(a[3 * i : 3 * i + 3], v) for i in range(3)]


def _euler(ca, sa, cb, sb, cc, sc, cols=(0, 1, 2)):
    """:func:`jumplab.rotations.euler_to_matrix` (x, then y, then z) from cosines and sines:
    the entries of the columns ``cols`` (the others None)."""
    e = [None] * 9
    if 0 in cols or 1 in cols:
        sasb, casb = _mul(sa, sb), _mul(ca, sb)
    if 0 in cols:
        e[0] = _mul(cb, cc)
        e[3] = _add(_mul(sasb, cc), _mul(ca, sc))
        e[6] = _sub(_mul(sa, sc), _mul(casb, cc))
    if 1 in cols:
        e[1] = -_mul(cb, sc)
        e[4] = _sub(_mul(ca, cc), _mul(sasb, sc))
        e[7] = _add(_mul(casb, sc), _mul(sa, cc))
    if 2 in cols:
        e[2], e[5], e[8] = sb, -_mul(sa, cb), _mul(ca, cb)
    return e


def _clip(x, lo, hi, out=None):
    return np.minimum(np.maximum(x, lo), hi, out=out)
