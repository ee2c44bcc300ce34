"""Small dense linear algebra for the compiled kernel, without temporaries."""

from __future__ import annotations

import numpy as np
from numba import njit

from .compiled import FAST, HOT


@njit(**HOT)
def copy_into(dst, src):
    """dst[:] = src for vectors of one length, element by element (numba's slice assignment may copy
    through a temporary, which the hot path cannot allocate, ``compiled.HOT``)."""
    for i in range(dst.shape[0]):
        dst[i] = src[i]


@njit(**HOT, fastmath=FAST)
def matvec(a, x, out, scale, accumulate):
    """out (+)= scale * a @ x: into ``out`` (``accumulate`` False) or added to it."""
    for r in range(a.shape[0]):
        acc = 0.0
        for k in range(a.shape[1]):
            acc += a[r, k] * x[k]
        if accumulate:
            out[r] += scale * acc
        else:
            out[r] = scale * acc


@njit(**HOT)
def cholesky_factor(a, work):
    """The lower Cholesky factor of a symmetric positive definite ``a`` into ``work`` (a untouched)."""
    n = a.shape[0]
    for i in range(n):
        for j in range(i + 1):
            acc = a[i, j]
            for k in range(j):
                acc -= work[i, k] * work[j, k]
            if i == j:
                work[i, i] = np.sqrt(acc)
            else:
                work[i, j] = acc / work[j, j]


@njit(**HOT, fastmath=FAST)
def cholesky_apply(work, b):
    """Solve L L^T x = b with the factor L in ``work`` (``cholesky_factor``); x overwrites b."""
    n = work.shape[0]
    for i in range(n):
        acc = b[i]
        for k in range(i):
            acc -= work[i, k] * b[k]
        b[i] = acc / work[i, i]
    for i in range(n - 1, -1, -1):
        acc = b[i]
        for k in range(i + 1, n):
            acc -= work[k, i] * b[k]
        b[i] = acc / work[i, i]


@njit(**HOT)
def cholesky_inverse(work, out):
    """The inverse of L L^T from its factor L in ``work`` (``cholesky_factor``) into ``out``, row by row
    (the inverse is symmetric: row i solves L L^T x = e_i)."""
    n = work.shape[0]
    for i in range(n):
        row = out[i]
        for k in range(n):
            row[k] = 0.0
        row[i] = 1.0
        cholesky_apply(work, row)


@njit(**HOT)
def cholesky_solve(a, b, work):
    """Solve a x = b for a symmetric positive definite ``a`` (its Cholesky factor goes into ``work``);
    x overwrites b."""
    cholesky_factor(a, work)
    cholesky_apply(work, b)


@njit(**HOT)
def plane_form(u0, u1, m, v0, v1):
    """u . (m v) for the 2-vectors u = (u0, u1), v = (v0, v1) and a 2x2 matrix m."""
    return u0 * (m[0, 0] * v0 + m[0, 1] * v1) + u1 * (m[1, 0] * v0 + m[1, 1] * v1)
