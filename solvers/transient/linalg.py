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
def small_inverse(a, out):
    """The inverse of a small general square matrix ``a`` into ``out`` by Gauss-Jordan elimination with
    partial pivoting; ``a`` is reduced to the identity on the way. A zero pivot leaves NaN in ``out``."""
    n = a.shape[0]
    for i in range(n):
        for k in range(n):
            out[i, k] = 1.0 if i == k else 0.0
    for c in range(n):
        p = c
        for r in range(c + 1, n):
            if abs(a[r, c]) > abs(a[p, c]):
                p = r
        if p != c:
            for k in range(n):
                a[c, k], a[p, k] = a[p, k], a[c, k]
                out[c, k], out[p, k] = out[p, k], out[c, k]
        pivot = a[c, c]
        if pivot == 0.0:
            out[:, :] = np.nan
            return
        for k in range(n):
            a[c, k] /= pivot
            out[c, k] /= pivot
        for r in range(n):
            f = a[r, c]
            if r != c and f != 0.0:
                for k in range(n):
                    a[r, k] -= f * a[c, k]
                    out[r, k] -= f * out[c, k]
