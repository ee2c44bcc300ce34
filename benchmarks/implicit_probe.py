"""Would another rule let the exact blade take longer or cheaper steps through the impact? (issue 15's
speed; docs/paper-notes.md, "The exact blade"; not a test, and not fast: a research probe in Python.)

The exact blade's 5 cm run is integrated from its start to ``END``, past the first impact, whose
transit-averaged load is the whole run's peak at 0.037 s. The harness calls the kernel's compiled
right-hand side from Python, under three rules at fixed steps:

- classical RK4 at 1 us, the check of the harness against the product's runs;
- the explicit central-difference rule (one evaluation a step, where RK4 takes four): what a step of the
  accuracy the impact needs costs at least;
- the trapezoidal rule, y1 = y0 + h/2 (f(y0) + f(y1)), which conserves a linear oscillator's energy at
  any step, as the Newmark average-acceleration rule does. Newton's iterations use the kernel's
  Jacobian (``stepping.jacobian``, central differences), taken again when the tips on the case change
  or an iteration does not cut the residual tenfold.

Each run prints the transit-averaged peak contact load (the total tip load averaged over the blade's
axial transit 2L/c_b, trapezoid rule), its time, the raw peak, the evaluations and Jacobians, and the
wall time.

``--switch step_us stride end [quiet]`` runs the central-difference rule instead with a contact-predicting
step (``switched_central_difference``): a long step of ``stride`` steps while no tip can reach the case
within it (and none has touched it for ``quiet`` seconds), to ``end`` [s].

Run:
    OPENBLAS_NUM_THREADS=1 python benchmarks/implicit_probe.py [step_us ...]   (default 2.5 5 10 20 40)
    OPENBLAS_NUM_THREADS=1 python benchmarks/implicit_probe.py --switch 6 3 1.2 0.005"""

from __future__ import annotations

import sys
import time

import numpy as np
import scipy.linalg as sla
from convergence_table import config

from pipeline.build import transient_setup_from
from solvers.transient.build import fresh, new_state
from solvers.transient.events import disk_radius
from solvers.transient.rhs import rhs
from solvers.transient.stepping import jacobian

#: the probe's end [s]: past the first impact's transit-averaged peak (0.037 s)
END = 0.045
#: Newton's convergence: |residual_i| <= ATOL + RTOL |y_i| for every component (above the noise of the
#: Jacobian's central differences, where the iterations stall)
RTOL, ATOL = 1e-8, 1e-10
MAX_ITERATIONS = 25


class Harness:
    """The exact blade's 5 cm model, its kernel and run state, and the counts of a probe's work."""

    def __init__(self, end: float = END):
        self.setup = transient_setup_from(config(["model.blade_model=exact", f"transient.duration={end}"]))
        self.kernel = fresh(self.setup.model)
        self.state = new_state(self.kernel)
        self.evaluations = self.jacobians = 0
        self.peak_radius = 0.0

    def f(self, t: float, y: np.ndarray) -> np.ndarray:
        """dy/dt at (t [s], y); the tips' forces [N] in ``state.tips.force``."""
        out = np.zeros_like(y)
        rhs(t, y, out, self.kernel, self.state)
        self.evaluations += 1
        return out

    def load(self) -> float:
        """The total tip load [N] at the last evaluation."""
        return float(self.state.tips.force.sum())

    def touching(self) -> tuple:
        return tuple(np.flatnonzero(self.state.tips.force > 0.0))

    def newton_matrix(self, t: float, y: np.ndarray, h: float):
        """The LU factors of I - h/2 J, J the Jacobian at (t, y) (theta' = Omega; Omega's own derivatives
        left out, a quasi-Newton matrix)."""
        n = y.size
        full = np.zeros((n, n))
        full[:n - 2, :n - 2] = jacobian(self.kernel, self.state, y, t)
        full[n - 2, n - 1] = 1.0
        self.jacobians += 1
        return sla.lu_factor(np.eye(n) - 0.5 * h * full)


def trapezoid(h: float) -> tuple[np.ndarray, np.ndarray, Harness]:
    """Fixed trapezoidal steps of h [s] to END: the step times [s], the total tip loads [N] there, the
    harness. A step whose Newton iterations do not converge raises RuntimeError."""
    hs = Harness()
    y = np.ascontiguousarray(hs.setup.initial_state(), dtype=float)
    t, f0 = 0.0, hs.f(0.0, y)
    times, loads = [0.0], [hs.load()]
    lu, contact = hs.newton_matrix(t, y, h), hs.touching()
    while t < END - 0.5 * h:
        z = y + h * f0
        last = np.inf
        for _ in range(MAX_ITERATIONS):
            f1 = hs.f(t + h, z)
            g = z - y - 0.5 * h * (f0 + f1)
            size = np.max(np.abs(g) / (ATOL + RTOL * np.abs(z)))
            if size <= 1.0:
                break
            if size > 0.1 * last or hs.touching() != contact:
                lu, contact = hs.newton_matrix(t + h, z, h), hs.touching()
            last = size
            z = z + sla.lu_solve(lu, -g)
        else:
            raise RuntimeError(f"trapezoid, step {h:g} s: Newton did not converge at t = {t + h:.6f} s")
        t, y, f0 = t + h, z, f1
        times.append(t)
        loads.append(hs.load())
    return np.array(times), np.array(loads), hs


def rk4(h: float) -> tuple[np.ndarray, np.ndarray, Harness]:
    """Classical RK4 in the same harness (the check of the harness against the product's runs)."""
    hs = Harness()
    y = np.ascontiguousarray(hs.setup.initial_state(), dtype=float)
    t = 0.0
    hs.f(t, y)
    times, loads = [0.0], [hs.load()]
    while t < END - 0.5 * h:
        k1 = hs.f(t, y)
        k2 = hs.f(t + h / 2, y + h / 2 * k1)
        k3 = hs.f(t + h / 2, y + h / 2 * k2)
        k4 = hs.f(t + h, y + h * k3)
        y = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        t += h
        hs.f(t, y)  # the tips' loads at the step
        times.append(t)
        loads.append(hs.load())
    return np.array(times), np.array(loads), hs


def central_difference(h: float, free_step: float | None = None, end: float = END
                       ) -> tuple[np.ndarray, np.ndarray, Harness]:
    """The explicit central-difference (Verlet, explicit Newmark beta = 0, gamma = 1/2) rule in the same
    harness: one evaluation a step, the rates in the accelerations predicted by half a step's
    acceleration. Positions are (q, theta), rates (q', Omega). Steps of h [s], or of ``free_step`` [s]
    while no tip touched the case at the last step; to ``end`` [s]. ``Harness.peak_radius``: the disk
    centre's largest radius [m] over the steps."""
    hs = Harness(end)
    y = np.ascontiguousarray(hs.setup.initial_state(), dtype=float)
    n = (y.size - 2) // 2
    pos, rate = np.r_[np.arange(n), 2 * n], np.r_[np.arange(n, 2 * n), 2 * n + 1]
    t = 0.0
    accel = hs.f(t, y)[rate]
    times, loads = [0.0], [hs.load()]
    while t < end - 0.5 * h:
        if free_step is not None and hs.load() == 0.0:
            h_now = min(free_step, end - t)
        else:
            h_now = h
        half = y[rate] + 0.5 * h_now * accel
        y[pos] += h_now * half
        y[rate] = half + 0.5 * h_now * accel  # the predicted rates the forces see
        t += h_now
        accel = hs.f(t, y)[rate]
        y[rate] = half + 0.5 * h_now * accel
        times.append(t)
        loads.append(hs.load())
        hs.peak_radius = max(hs.peak_radius, disk_radius(y, hs.kernel))
    return np.array(times), np.array(loads), hs


def far_from_case(hs: Harness, step: float) -> bool:
    """Whether no tip touched the case at the last evaluation and none can reach it within ``step`` [s] at
    its radial rate there (``Scratch.reach``, ``reach_rate``: each present tip's reach and its rate)."""
    s, present = hs.kernel.scratch, hs.state.present
    reach = s.reach[present] + np.maximum(s.reach_rate[present], 0.0) * step
    return hs.load() == 0.0 and bool(np.all(reach < hs.kernel.contact.clearance))


def switched_central_difference(h: float, stride: int, end: float = END, quiet: float = 0.0
                                ) -> tuple[np.ndarray, np.ndarray, Harness]:
    """The central-difference rule with a contact-predicting step: a long step of ``stride`` h [s] while
    ``far_from_case`` before and after it and no tip has touched the case for ``quiet`` [s], else steps of
    h; a long step that ends near the case is taken again from its start in a step of h (the state and
    its acceleration restored). The steps stay on the
    grid of h. Stops at ``end`` [s] or when the disk centre leaves 0.3 m (a blow-up; printed with the
    long steps and retakes so far). ``Harness.peak_radius`` as ``central_difference``."""
    hs = Harness(end)
    y = np.ascontiguousarray(hs.setup.initial_state(), dtype=float)
    n = (y.size - 2) // 2
    pos, rate = np.r_[np.arange(n), 2 * n], np.r_[np.arange(n, 2 * n), 2 * n + 1]
    accel = hs.f(0.0, y)[rate]
    times, loads = [0.0], [hs.load()]
    done, total, longs, retakes = 0, int(round(end / h)), 0, 0
    touched = -np.inf  # the last step's time with a tip on the case [s]

    def step(accel: np.ndarray, size: float, t: float) -> np.ndarray:
        half = y[rate] + 0.5 * size * accel
        y[pos] += size * half
        y[rate] = half + 0.5 * size * accel
        new = hs.f(t + size, y)[rate]
        y[rate] = half + 0.5 * size * new
        return new

    while done < total:
        t, long = done * h, stride * h
        if stride > 1 and done + stride <= total and t - touched >= quiet and far_from_case(hs, long):
            before, carried = y.copy(), accel.copy()
            accel = step(accel, long, t)
            if far_from_case(hs, long):
                done, longs = done + stride, longs + 1
            else:
                y[:], retakes = before, retakes + 1
                accel, done = step(carried, h, t), done + 1
        else:
            accel, done = step(accel, h, t), done + 1
        times.append(done * h)
        loads.append(hs.load())
        if hs.load() > 0.0:
            touched = done * h
        radius = disk_radius(y, hs.kernel)
        hs.peak_radius = max(hs.peak_radius, radius)
        if not radius < 0.3:
            print(f"blew up at {done * h:.6f} s after {longs} long steps and {retakes} retakes", flush=True)
            break
    hs.longs, hs.retakes = longs, retakes
    return np.array(times), np.array(loads), hs


def transit_peak(times: np.ndarray, loads: np.ndarray, window: float) -> tuple[float, float]:
    """The largest average of the load over [t - window, t] (trapezoid rule between the steps, the load
    zero before the start) and its time [s]."""
    area = np.concatenate([[0.0], np.cumsum(0.5 * (loads[1:] + loads[:-1]) * np.diff(times))])
    before = np.interp(times - window, times, area, left=0.0)
    average = (area - before) / window
    i = int(np.argmax(average))
    return float(average[i]), float(times[i])


def main(steps_us: list[float]) -> None:
    runs = ([("RK4", 1.0, rk4)] + [("central difference", s, central_difference) for s in steps_us]
            + [("trapezoid", s, trapezoid) for s in steps_us])
    print("| rule | step [us] | transit-averaged load [MN] | at [s] | raw peak [MN] | evaluations | Jacobians | "
          "wall [s] |")
    print("|---|---|---|---|---|---|---|---|")
    for name, step, method in runs:
        t0 = time.perf_counter()
        try:
            times, loads, hs = method(step * 1e-6)
        except RuntimeError as err:
            print(f"| {name} | {step:g} | {err} |")
            continue
        window = hs.kernel.contact.transit_time
        peak, at = transit_peak(times, loads, window)
        print(f"| {name} | {step:g} | {peak / 1e6:.3f} | {at:.4f} | {loads.max() / 1e6:.2f} | {hs.evaluations} | "
              f"{hs.jacobians} | {time.perf_counter() - t0:.0f} |", flush=True)


def switched(step_us: float, stride: int, end: float, quiet: float) -> None:
    """``switched_central_difference`` at h = ``step_us`` [us] and a long step of ``stride`` h, to ``end`` [s],
    long steps ``quiet`` [s] after the last contact."""
    t0 = time.perf_counter()
    times, loads, hs = switched_central_difference(step_us * 1e-6, stride, end, quiet)
    peak, at = transit_peak(times, loads, hs.kernel.contact.transit_time)
    print(f"switched central difference, {step_us:g} / {stride * step_us:g} us, quiet {quiet:g} s, to "
          f"{times[-1]:.4f} s: transit-averaged load {peak / 1e6:.3f} MN at {at:.4f} s, movement "
          f"{hs.peak_radius * 100:.3f} cm, {hs.evaluations} evaluations, {hs.longs} long steps, {hs.retakes} "
          f"retaken, {time.perf_counter() - t0:.0f} s")


if __name__ == "__main__":
    if sys.argv[1:2] == ["--switch"]:  # --switch step_us stride end [quiet]
        switched(float(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4]), float((sys.argv[5:] or [0.0])[0]))
    else:
        main([float(a) for a in sys.argv[1:]] or [2.5, 5.0, 10.0, 20.0, 40.0])
