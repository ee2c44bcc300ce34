"""The axial part of an exact blade's impact alone (docs/paper-notes.md, "The exact blade", "Not yet";
not a test): a uniform rod with the default blade's E_b A_b / L = 5.85e8 N/m and rho_b A_b = 10 kg/m,
its root driven at v = 5 m/s into the default case spring (1e10 N/m) at its tip from first touch, for
1.2 ms (4.6 axial transits). Its transit-averaged contact load (the largest average over 2 L / c_b, as
the transient's summary) on

- an 800-element lumped-mass rod by central differences (the continuum's reference),
- the exact blade's axial basis (its lowest axial mode(s) at rest and the uniform strain of a tip
  thrust) by RK4 at 20, 10 and 5 steps a period of its fastest mode pressed on the case, and by
  Newmark's rule at larger steps: the trapezoidal rule (beta 1/4, gamma 1/2: no numerical damping)
  and two damping ones (gamma 0.6 and 1),
- and with a case dashpot (``rub.case_damping``) at a resolved step,

to see what the stiff axial part asks of an implicit step. Run:
    python benchmarks/rod_impact.py"""

from __future__ import annotations

import numpy as np
from scipy.linalg import eigh

LENGTH, AXIAL_STIFFNESS, MASS_PER_LENGTH = 1.0, 5.85e8, 10.0  # L [m], E_b A_b [N], rho_b A_b [kg/m]
WAVE_SPEED = np.sqrt(AXIAL_STIFFNESS / MASS_PER_LENGTH)  # c_b [m/s]
TRANSIT = 2.0 * LENGTH / WAVE_SPEED  # the window of the transit-averaged load [s]
CASE, SPEED, DURATION = 1.0e10, 5.0, 1.2e-3  # case stiffness [N/m], root speed [m/s], run [s]


def transit_peak(t: np.ndarray, force: np.ndarray) -> float:
    """The largest average [N] of the load, linear between its samples, over a window TRANSIT [s]."""
    fine = np.linspace(0.0, t[-1], 200_001)
    f = np.interp(fine, t, force)
    integral = np.concatenate([[0.0], np.cumsum(0.5 * (f[1:] + f[:-1]) * np.diff(fine))])
    ends = fine[fine >= TRANSIT]
    return float(((np.interp(ends, fine, integral) - np.interp(ends - TRANSIT, fine, integral)) / TRANSIT).max())


def continuum(elements: int = 800) -> tuple[np.ndarray, np.ndarray]:
    """The lumped-mass rod's load history (t [s], F [N]) by central differences at 0.2 of the wave's
    step."""
    dx = LENGTH / elements
    mass = np.full(elements + 1, MASS_PER_LENGTH * dx)
    mass[[0, -1]] /= 2.0
    dt = 0.2 * dx / WAVE_SPEED
    u, ud = np.zeros(elements + 1), np.zeros(elements + 1)

    def acceleration(t: float) -> tuple[np.ndarray, float]:
        f = np.zeros(elements + 1)
        strain_force = AXIAL_STIFFNESS * np.diff(u) / dx
        f[:-1] += strain_force
        f[1:] -= strain_force
        load = CASE * max(SPEED * t + u[-1], 0.0)
        f[-1] -= load
        a = f / mass
        a[0] = 0.0  # the root moves at SPEED: u is measured from it
        return a, load

    a, _ = acceleration(0.0)
    times, loads = [0.0], [0.0]
    for i in range(int(DURATION / dt)):
        ud += 0.5 * dt * a
        u += dt * ud
        a, load = acceleration((i + 1) * dt)
        ud += 0.5 * dt * a
        times.append((i + 1) * dt)
        loads.append(load)
    return np.array(times), np.array(loads)


def axial_basis(modes: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """M, K of the clamped-free rod's lowest ``modes`` modes sin((2j+1) pi s / 2L) and the uniform strain
    s / L (Gauss quadrature), and the functions' tip values."""
    s, w = np.polynomial.legendre.leggauss(400)
    s, w = 0.5 * LENGTH * (s + 1.0), 0.5 * LENGTH * w
    waves = [(2 * j + 1) * np.pi / (2.0 * LENGTH) for j in range(modes)]
    shapes = np.array([np.sin(kj * s) for kj in waves] + [s / LENGTH])
    slopes = np.array([kj * np.cos(kj * s) for kj in waves] + [np.ones_like(s) / LENGTH])
    tip = np.array([np.sin(kj * LENGTH) for kj in waves] + [1.0])
    return MASS_PER_LENGTH * (shapes * w) @ shapes.T, AXIAL_STIFFNESS * (slopes * w) @ slopes.T, tip


def case_load(q: np.ndarray, qd: np.ndarray, t: float, tip: np.ndarray, damping: float) -> float:
    """The case's load [N] on the tip: k g + c g' while the tip is in (g > 0), never pulling."""
    gap = SPEED * t + tip @ q
    return max(CASE * gap + damping * (SPEED + tip @ qd), 0.0) if gap > 0.0 else 0.0


def rk4(basis: tuple, step: float, damping: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """The basis's load history by classical RK4 at ``step`` [s]."""
    mass, stiffness, tip = basis
    inverse, n = np.linalg.inv(mass), tip.size

    def rate(t: float, y: np.ndarray) -> np.ndarray:
        q, qd = y[:n], y[n:]
        return np.concatenate([qd, inverse @ (-stiffness @ q - case_load(q, qd, t, tip, damping) * tip)])

    y, t, times, loads = np.zeros(2 * n), 0.0, [0.0], [0.0]
    while t < DURATION:
        k1 = rate(t, y)
        k2 = rate(t + step / 2, y + step / 2 * k1)
        k3 = rate(t + step / 2, y + step / 2 * k2)
        k4 = rate(t + step, y + step * k3)
        y, t = y + step / 6 * (k1 + 2 * k2 + 2 * k3 + k4), t + step
        times.append(t)
        loads.append(case_load(y[:n], y[n:], t, tip, damping))
    return np.array(times), np.array(loads)


def newmark(basis: tuple, step: float, beta: float = 0.25, gamma: float = 0.5) -> tuple[np.ndarray, np.ndarray]:
    """The basis's load history by Newmark's rule at ``step`` [s] (Newton on the one-sided case spring)."""
    mass, stiffness, tip = basis
    q, qd, t = np.zeros(tip.size), np.zeros(tip.size), 0.0
    a = np.zeros(tip.size)
    times, loads = [0.0], [0.0]
    while t < DURATION:
        t_next = t + step
        predicted = q + step * qd + step * step * (0.5 - beta) * a
        a_next = a.copy()
        for _ in range(50):
            q_next = predicted + beta * step * step * a_next
            gap = SPEED * t_next + tip @ q_next
            tangent = CASE if gap > 0.0 else 0.0
            residual = mass @ a_next + stiffness @ q_next + CASE * max(gap, 0.0) * tip
            jacobian = mass + beta * step * step * (stiffness + tangent * np.outer(tip, tip))
            change = np.linalg.solve(jacobian, -residual)
            a_next += change
            if np.abs(change).max() <= 1e-12 * (1.0 + np.abs(a_next).max()):
                break
        q_next = predicted + beta * step * step * a_next
        qd = qd + step * ((1.0 - gamma) * a + gamma * a_next)
        q, a, t = q_next, a_next, t_next
        times.append(t)
        loads.append(CASE * max(SPEED * t + tip @ q, 0.0))
    return np.array(times), np.array(loads)


def main() -> None:
    reference = transit_peak(*continuum())
    print(f"continuum (800 elements): transit-averaged load {reference / 1e6:.4f} MN over {TRANSIT * 1e3:.3f} ms")
    for modes in (1, 3):
        basis = axial_basis(modes)
        mass, stiffness, tip = basis
        top = np.sqrt(eigh(stiffness + CASE * np.outer(tip, tip), mass, eigvals_only=True).max())
        period = 2.0 * np.pi / top
        print(f"\n{modes} axial mode(s) and the tip thrust's strain: pressed on the case {top:.4g} rad/s, "
              f"period {period * 1e6:.1f} us")
        runs = [(f"RK4, {n} steps a period", rk4, (period / n,)) for n in (20, 10, 5)]
        runs += [(f"trapezoidal rule, {h * 1e6:.0f} us", newmark, (h,)) for h in (20e-6, 47e-6)]
        runs += [(f"Newmark gamma {g}, 47 us", newmark, (47e-6, (g + 0.5) ** 2 / 4, g)) for g in (0.6, 1.0)]
        runs += [(f"RK4, 20 a period, case dashpot {c:.3g} N s/m", rk4, (period / 20, c)) for c in (2e4, 7.65e4, 1.9e5)]
        for label, method, args in runs:
            load = transit_peak(*method(basis, *args))
            print(f"  {label:44s} {load / 1e6:.4f} MN ({load / reference - 1:+.2%} of the continuum's)")

if __name__ == "__main__":
    main()
