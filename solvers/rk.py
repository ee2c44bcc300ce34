"""Explicit Runge-Kutta methods as data: Butcher tableaux, the integrator settings of a run, and a plain
fixed-step stepper over a tableau (Python, for small systems, tests and references). The rotor's
compiled integrator (``solvers.transient``) takes the same tableaux."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from .rules import Choice, Either, Number, check, param


@dataclass(frozen=True)
class Tableau:
    """Explicit Runge-Kutta method: nodes c, coefficients A (strictly lower triangular), weights b, and
    its order; an embedded pair also has ``error`` = b - b_hat, the weights of its local error estimate
    (b_hat those of the embedded solution of order ``embedded_order``), and is first-same-as-last when
    its last stage is the next step's first (``fsal``)."""

    name: str
    order: int
    c: np.ndarray
    a: np.ndarray
    b: np.ndarray
    error: np.ndarray | None = None
    embedded_order: int = 0
    fsal: bool = False
    #: a rule of the second-order equations x'' = a(x, x') instead of a Runge-Kutta method of y' = f(y)
    #: (``CentralDifference``: the compiled loop ``loop.integrate_central``)
    second_order: bool = False

    @property
    def adaptive(self) -> bool:
        """Whether the method estimates its local error (an embedded pair: error-controlled steps)."""
        return self.error is not None

    @property
    def stages(self) -> int:
        return self.b.size

    def arrays(self) -> TableauArrays:
        """The tableau as the compiled integrator takes it."""
        error = np.zeros(self.stages) if self.error is None else self.error
        return TableauArrays(a=np.ascontiguousarray(self.a, dtype=float), b=np.ascontiguousarray(self.b, dtype=float),
                             c=np.ascontiguousarray(self.c, dtype=float), e=np.ascontiguousarray(error, dtype=float))

    def amplification(self, z: np.ndarray) -> np.ndarray:
        """The stability function R(z) = 1 + z b^T (I - z A)^-1 1 of y' = lambda y, z = h lambda: the factor
        a step multiplies the solution by (|R| <= 1: the step is stable). For an explicit method (A strictly
        lower triangular, so nilpotent) the polynomial 1 + sum_k b^T A^(k-1) 1 z^k, k = 1..s."""
        if np.any(np.triu(self.a) != 0):
            raise ValueError("amplification: an implicit tableau (A not strictly lower triangular)")
        ak = np.ones(self.stages)
        coefficients = [1.0]
        for _ in range(self.stages):
            coefficients.append(float(self.b @ ak))
            ak = self.a @ ak
        return np.polynomial.polynomial.polyval(np.asarray(z, dtype=complex), coefficients)

    def stable_step(self, eigenvalues: np.ndarray, duration: float, growth: float = 1e-3) -> float:
        """The largest step [s] for which no mode of ``eigenvalues`` [1/s] (a linear system's) grows by more
        than ``growth`` over ``duration`` [s] beyond its exact growth: |R(h lambda)| / max(1, |e^(h lambda)|)
        - 1 <= growth h / duration for all of them (bisection; a mode that grows in fact, Re lambda > 0,
        may grow as fast in the integration, a decaying one may not grow).

        A method whose R exceeds 1 near the imaginary axis (Butcher's RK6: |R(0.5 i)| = 1 + 2.4e-6) feeds
        undamped modes a little at every step; the bound keeps that below ``growth`` over the run."""
        lam = np.asarray(eigenvalues, dtype=complex)
        lam = lam[np.abs(lam) > 0]
        if not lam.size:
            return np.inf

        def stable(h: float) -> bool:
            exact = np.maximum(1.0, np.exp(h * lam.real))
            return bool((np.abs(self.amplification(h * lam)) / exact).max() - 1.0 <= growth * h / duration)

        lo, hi = 0.0, 4.0 / np.abs(lam).max()
        while stable(hi):
            lo, hi = hi, 2.0 * hi
        for _ in range(40):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if stable(mid) else (lo, mid)
        return lo


class TableauArrays(NamedTuple):
    """A, b, c of a tableau for numba, and the error weights e = b - b_hat (zeros for a fixed-step method)."""

    a: np.ndarray
    b: np.ndarray
    c: np.ndarray
    e: np.ndarray


RK4 = Tableau("rk4", 4, np.array([0.0, 0.5, 0.5, 1.0]),
              np.array([[0, 0, 0, 0], [0.5, 0, 0, 0], [0, 0.5, 0, 0], [0, 0, 1.0, 0]], dtype=float),
              np.array([1, 2, 2, 1], dtype=float) / 6.0)

#: Butcher's 7-stage sixth-order method (J.C. Butcher, J. Austral. Math. Soc. 4, 1964), the paper's choice.
RK6 = Tableau("rk6", 6, np.array([0.0, 1 / 3, 2 / 3, 1 / 3, 0.5, 0.5, 1.0]),
              np.array([[0, 0, 0, 0, 0, 0, 0],
                        [1 / 3, 0, 0, 0, 0, 0, 0],
                        [0, 2 / 3, 0, 0, 0, 0, 0],
                        [1 / 12, 1 / 3, -1 / 12, 0, 0, 0, 0],
                        [-1 / 16, 9 / 8, -3 / 16, -3 / 8, 0, 0, 0],
                        [0, 9 / 8, -3 / 8, -3 / 4, 1 / 2, 0, 0],
                        [9 / 44, -9 / 11, 63 / 44, 18 / 11, 0, -16 / 11, 0]], dtype=float),
              np.array([11 / 120, 0, 27 / 40, 27 / 40, -4 / 15, -4 / 15, 11 / 120]))

#: Dormand and Prince's 5(4) pair (J.R. Dormand, P.J. Prince, J. Comput. Appl. Math. 6, 1980; Hairer, Norsett,
#: Wanner, Solving ODEs I, Table II.5.2): the fifth-order solution propagated, the embedded fourth-order
#: one for the error estimate, first-same-as-last (six evaluations a step).
DP54_B = np.array([35 / 384, 0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84, 0])
DP54_B_HAT = np.array([5179 / 57600, 0, 7571 / 16695, 393 / 640, -92097 / 339200, 187 / 2100, 1 / 40])
DP54 = Tableau("dp54", 5, np.array([0.0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1.0, 1.0]),
               np.array([[0, 0, 0, 0, 0, 0, 0],
                         [1 / 5, 0, 0, 0, 0, 0, 0],
                         [3 / 40, 9 / 40, 0, 0, 0, 0, 0],
                         [44 / 45, -56 / 15, 32 / 9, 0, 0, 0, 0],
                         [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729, 0, 0, 0],
                         [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656, 0, 0],
                         [35 / 384, 0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84, 0]], dtype=float),
               DP54_B, error=DP54_B - DP54_B_HAT, embedded_order=4, fsal=True)

#: The classical RK4 with an embedded third-order solution from its first-same-as-last fifth stage
#: f(t + h, y_1): b_hat = (1/6, 1/3, 1/3, 0, 1/6) meets the four third-order conditions (tests), so the
#: error estimate h (k_4 - k_5) / 6 costs no evaluation beyond the next step's first. It keeps RK4's
#: stability on the imaginary axis (|h lambda| < 2.83; Dormand-Prince's 5(4) is unstable there beyond
#: about 1), which sets the step of the lightly damped blade modes.
RK43 = Tableau("rk43", 4, np.array([0.0, 0.5, 0.5, 1.0, 1.0]),
               np.array([[0, 0, 0, 0, 0], [0.5, 0, 0, 0, 0], [0, 0.5, 0, 0, 0], [0, 0, 1.0, 0, 0],
                         [1 / 6, 1 / 3, 1 / 3, 1 / 6, 0]], dtype=float),
               np.array([1, 2, 2, 1, 0], dtype=float) / 6.0, error=np.array([0, 0, 0, 1, -1], dtype=float) / 6.0,
               embedded_order=3, fsal=True)

@dataclass(frozen=True)
class CentralDifference(Tableau):
    """The explicit central-difference rule (Verlet; explicit Newmark, beta = 0, gamma = 1/2) of x'' = a(x, x')
    with x the positions and v the rates: v_half = v_0 + h/2 a_0, x_1 = x_0 + h v_half, a_1 = a(x_1, v_0 + h a_0)
    (the rates the forces see predicted by a step of a_0), v_1 = v_half + h/2 a_1. One evaluation a step (a_1
    is the next step's a_0), second order, no numerical damping of an undamped mode: stable for h omega < 2
    (Hughes, The Finite Element Method, 9.1); damping shortens the limit (h c < 1 for a first-order mode
    x'' = -c x', since the carried accelerations saw the predicted rates). Its one "stage" (b = 1) counts
    the evaluation."""

    def amplification(self, z: np.ndarray) -> np.ndarray:
        """The largest factor a step multiplies a mode by, for z = h lambda: the spectral radius of the rule's
        step on (x, h v, h^2 a), the acceleration carried from the step before (where the forces saw the
        predicted rates), for a complex lambda taken as the eigenvalue of a second-order mode
        x'' + c x' + omega^2 x = 0 (omega^2 = |lambda|^2, c = -2 Re lambda), a real one as a first-order mode
        v' = lambda v (omega = 0, c = -lambda: the position then free, its factor 1 left out)."""
        z = np.asarray(z, dtype=complex)
        second = z.imag != 0.0
        w2 = np.where(second, np.abs(z) ** 2, 0.0)  # omega^2 h^2
        damping = np.where(second, -2.0 * z.real, -z.real)  # c h
        step = np.zeros(z.shape + (3, 3))
        for column, (x, w, a) in enumerate(np.eye(3)):
            x1 = x + w + 0.5 * a
            a1 = -w2 * x1 - damping * (w + a)
            step[..., 0, column], step[..., 1, column], step[..., 2, column] = x1, w + 0.5 * (a + a1), a1
        full = np.abs(np.linalg.eigvals(step)).max(axis=-1)
        rates = np.abs(np.linalg.eigvals(step[..., 1:, 1:])).max(axis=-1)
        return np.where(second, full, rates)


CD = CentralDifference("cd", 2, np.array([0.0]), np.zeros((1, 1)), np.array([1.0]), second_order=True)

TABLEAUX = {"rk4": RK4, "rk6": RK6, "rk43": RK43, "dp54": DP54, "cd": CD}


@dataclass(frozen=True)
class Integrator:
    """The integrator of a run (conf/integrator/*.yaml): ``method`` (a name of ``TABLEAUX``) and its
    ``step`` [s] or 'auto' (chosen for the model by ``solvers.transient.stepping``, within the method's
    stability limit, resolving the contact; step-size study: benchmarks/step_study.py). A fixed-step
    method (rk4, rk6) takes that step throughout; an error-controlled one (an embedded pair: rk43, dp54)
    takes the step as its ceiling and chooses each step below it so that the local error estimate stays
    within ``tolerance`` relative to the state plus ``absolute_tolerance`` [m] (displacements; rates
    per second of the top spin [rad/s], angles per metre of tip radius)."""

    method: str = param("rk43", Choice(tuple(TABLEAUX)))
    step: float | str = param("auto", Either((Choice(("auto",)), Number("s", gt=0, le=1e-3))))
    tolerance: float = param(1e-3, Number("-", gt=1e-12, lt=1))
    absolute_tolerance: float = param(1e-5, Number("m", gt=1e-15, le=1e-2))

    @property
    def automatic(self) -> bool:
        return self.step == "auto"

    @property
    def adaptive(self) -> bool:
        """Whether the steps are error-controlled (an embedded pair)."""
        return self.tableau.adaptive

    def __post_init__(self) -> None:
        check(self)

    @property
    def tableau(self) -> Tableau:
        return TABLEAUX[self.method]


def integrate(f: Callable[[float, np.ndarray], np.ndarray], y0: np.ndarray, step: float, steps: int,
              tableau: Tableau) -> tuple[np.ndarray, np.ndarray]:
    """y' = f(t, y) from y(0) = ``y0`` by ``steps`` fixed steps of ``step`` [s] with ``tableau`` (for the
    central difference, y = (x, x') with f = (x', x''): ``central_difference``).

    Returns (times (steps + 1,) [s], states (steps + 1, n))."""
    if tableau.second_order:
        return central_difference(f, y0, step, steps)
    y = np.array(y0, dtype=float)
    out = np.empty((steps + 1, y.size))
    out[0] = y
    k = np.zeros((tableau.stages, y.size))
    t = 0.0
    for i in range(steps):
        for s in range(tableau.stages):
            k[s] = f(t + tableau.c[s] * step, y + step * (tableau.a[s, :s] @ k[:s]))
        y = y + step * (tableau.b @ k)
        t += step
        out[i + 1] = y
    return np.arange(steps + 1) * step, out


def central_difference(f: Callable[[float, np.ndarray], np.ndarray], y0: np.ndarray, step: float,
                       steps: int) -> tuple[np.ndarray, np.ndarray]:
    """y = (x, v) with y' = f(t, y) = (v, a(t, x, v)) by ``steps`` central-difference steps of ``step`` [s]
    (``CentralDifference``; Python, for small systems and tests). Returns (times [s], states)."""
    y = np.array(y0, dtype=float)
    n = y.size // 2
    out = np.empty((steps + 1, y.size))
    out[0] = y
    accel = f(0.0, y)[n:]
    for i in range(steps):
        half = y[n:] + 0.5 * step * accel
        y[:n] += step * half
        y[n:] = half + 0.5 * step * accel
        accel = f((i + 1) * step, y)[n:]
        y[n:] = half + 0.5 * step * accel
        out[i + 1] = y
    return np.arange(steps + 1) * step, out


class AdaptiveRun(NamedTuple):
    """An error-controlled integration: times (accepted steps + 1,) [s], states (..., n), rejected steps."""

    times: np.ndarray
    states: np.ndarray
    rejected: int


def integrate_adaptive(f: Callable[[float, np.ndarray], np.ndarray], y0: np.ndarray, duration: float,
                       tableau: Tableau, tolerance: float, absolute: float | np.ndarray,
                       max_step: float) -> AdaptiveRun:
    """y' = f(t, y) from y(0) = ``y0`` to t = ``duration`` [s] by steps of the embedded pair ``tableau``
    (first-same-as-last), each kept within the local error ``tolerance`` (relative) and ``absolute``
    (per component) by the compiled controller that the transient uses (``solvers.embedded``), at most
    ``max_step`` [s], the last landing on ``duration``. Python, for small systems and tests."""
    from .embedded import error_norm, landing, next_step

    if not (tableau.adaptive and tableau.fsal):
        raise ValueError(f"{tableau.name}: not an embedded first-same-as-last pair")
    y = np.array(y0, dtype=float)
    scale = np.broadcast_to(np.asarray(absolute, dtype=float), y.shape).copy()
    exponent = 1.0 / (tableau.embedded_order + 1)
    k = np.zeros((tableau.stages, y.size))
    k[0] = f(0.0, y)
    t, h, rejected, just_rejected = 0.0, float(max_step), 0, False
    times, states = [0.0], [y.copy()]
    while t < duration:
        step, due = landing(min(h, max_step), duration - t)
        for s in range(1, tableau.stages):
            k[s] = f(t + tableau.c[s] * step, y + step * (tableau.a[s, :s] @ k[:s]))
        new = y + step * (tableau.b @ k)
        err = error_norm(y, new, k, step, tableau.error, scale, tolerance)
        if not err <= 1.0:
            rejected, just_rejected = rejected + 1, True
            h = next_step(step, err, exponent, True)
            if h < 1e-12 * max_step:
                raise FloatingPointError(f"integrate_adaptive: the step fell to {h:.3g} s at t = {t:.6g} s")
            continue
        t, y = (duration if due else t + step), new
        k[0] = k[-1]
        if not due:
            h = next_step(step, err, exponent, just_rejected)
        just_rejected = False
        times.append(t)
        states.append(y.copy())
    return AdaptiveRun(np.array(times), np.array(states), rejected)
