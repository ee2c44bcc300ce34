"""Benchmark (issue 14): integrators on the same compiled right-hand side, at matched accuracy, in one run.

The default model (Legendre m = 12, 28 blades on the Ritz basis of 7 coordinates, 446 states) over the
first ``duration`` s after the blade loss, in the 5 cm contact case and in a smooth case (clearance 100 cm,
no contact). The reference is fixed-step RK4 at a quarter of its automatic step (3.75 us). Each integrator runs at the
loosest tolerance of a ladder whose peak (the contact case: the largest total contact load; the smooth
case: the largest disk-centre radius), taken over every accepted step, is within 0.1 % of the
reference's:

- tiprub's compiled loop: the default rk43 (error-controlled RK4) at its default tolerance and at the loosest
  tolerance of the same ladder that matches (``integrator.tolerance``, absolute_tolerance = tolerance x 1e-2 m
  as scipy's), and fixed-step RK4 at its automatic step;
- scipy's solve_ivp DOP853 and LSODA calling the same compiled right-hand side (``solvers.transient.rhs``
  through a thin Python function holding the kernel's arrays), atol = rtol x 1e-2 m.

Printed: evaluations, wall time, the peak's error, and the ratios to rk43; first, the default job's whole
transient (5 cm, its full duration) in wall seconds per simulated second, its set-up (the bladed rotor, the
initial state, the step's Jacobian and eigenvalues) and the integration apart. One BLAS thread.
Run: OPENBLAS_NUM_THREADS=1 python benchmarks/bench_integrators.py [seconds, default 0.05]"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np
from hydra import compose, initialize_config_dir
from scipy.integrate import solve_ivp

from pipeline.stages.transient import simulate, transient_setup_from
from solvers.transient.build import fresh, new_state
from solvers.transient.events import disk_radius
from solvers.transient.rhs import rhs, tip_state

CONF = Path(__file__).resolve().parents[1] / "conf"
LADDER = (1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5)
MATCH = 1e-3


def config(overrides):
    with initialize_config_dir(config_dir=str(CONF), version_base="1.3"):
        return compose(config_name="config", overrides=["stage=transient", *overrides])


def ours(case, duration, integrator):
    """(peak, evaluations, wall [s]) of tiprub's loop (the step basis and set-up excluded from the wall)."""
    from solvers import transient

    setup = transient_setup_from(config(case + [f"transient.duration={duration}", *integrator]))
    y0 = setup.initial_state()
    t0 = time.perf_counter()
    res = transient.run(setup.model, y0, setup.options, setup.integrator)
    wall = time.perf_counter() - t0
    basis = time.perf_counter()
    setup.step(check=False)
    wall -= time.perf_counter() - basis  # the step's choice, which run() makes too, is not integration
    return res, wall


def default_transient() -> None:
    """The default job's transient (5 cm) over its whole duration: wall per simulated second, best of two."""
    from pipeline import build
    from solvers import transient

    best = None
    for _ in range(2):
        cfg = config([])  # its composition is Hydra's, not the transient's
        build._last_setup.clear()  # the set-up built anew, not the cached one of the same config
        t0 = time.perf_counter()
        setup = transient_setup_from(cfg)
        y0, step = setup.initial_state(), setup.step(True)
        t1 = time.perf_counter()
        res = transient.run(setup.model, y0, setup.options, setup.integrator, choice=step)
        t2 = time.perf_counter()
        if best is None or t2 - t0 < best[0] + best[1]:
            best = (t1 - t0, t2 - t1, res)
    prep, run, res = best
    span = float(res.time[-1])
    print(f"default transient, {span:g} s at 5 cm: {(prep + run) / span:.3f} s of wall per simulated second "
          f"(set-up {prep:.2f} s, integration {run:.2f} s = {run / span:.3f} s/s; {res.steps} steps, "
          f"{res.evaluations} evaluations)")


def peak_of(res, contact):
    return float(res.peaks.contact_load[0] if contact else res.peaks.disk_radius[0])


def scipy_run(case, duration, method, rtol):
    """(peak over the accepted steps, evaluations, wall [s]) of solve_ivp on the compiled right-hand side."""
    setup = transient_setup_from(config(case + [f"transient.duration={duration}"]))
    kernel, state = fresh(setup.model), None
    state = new_state(kernel)
    y0 = setup.initial_state()

    def f(t, y):
        out = np.empty_like(y)
        rhs(t, np.ascontiguousarray(y), out, kernel, state)
        return out

    t0 = time.perf_counter()
    sol = solve_ivp(f, (0.0, duration), y0, method=method, rtol=rtol, atol=rtol * 1e-2)
    wall = time.perf_counter() - t0
    loads, radii = [], []
    for y in sol.y.T:  # the peaks at every accepted step (not timed)
        yy = np.ascontiguousarray(y)
        tip_state(yy, kernel, state)
        loads.append(state.tips.force.sum())
        radii.append(disk_radius(yy, kernel))
    return (max(loads), max(radii)), int(sol.nfev), wall, sol.status


def main(duration: float = 0.05) -> None:
    simulate(config(["transient.duration=0.002"]), progress=False)  # compile (cached afterwards)
    default_transient()
    cases = {"5 cm contact": (["clearance=5"], True), "smooth (no contact)": (["clearance=100"], False)}
    print(f"first {duration} s after the blade loss, default model; peaks within {MATCH:.1%} of fixed RK4 at 3.75 us")
    for label, (case, contact) in cases.items():
        ref, _ = ours(case, duration, ["integrator=rk4", "integrator.step=3.75e-6"])
        target = peak_of(ref, contact)
        rows = {}
        for name, integ in (("tiprub rk43 (default)", []), ("tiprub rk4, fixed auto step", ["integrator=rk4"])):
            res, wall = ours(case, duration, integ)
            rows[name] = (wall, res.evaluations, peak_of(res, contact) / target - 1, "")
        for tol in LADDER:
            tolerances = [f"integrator.tolerance={tol}", f"integrator.absolute_tolerance={tol * 1e-2}"]
            res, wall = ours(case, duration, tolerances)
            err = peak_of(res, contact) / target - 1
            if abs(err) <= MATCH:
                rows["tiprub rk43 (matched)"] = (wall, res.evaluations, err, f"tolerance {tol:g}")
                break
        else:
            rows["tiprub rk43 (matched)"] = (wall, res.evaluations, err, "no tolerance of the ladder matched")
        for method in ("DOP853", "LSODA"):
            for rtol in LADDER:
                peaks, nfev, wall, status = scipy_run(case, duration, method, rtol)
                err = peaks[0 if contact else 1] / target - 1
                if status == 0 and abs(err) <= MATCH:
                    rows[f"scipy {method} (compiled RHS)"] = (wall, nfev, err, f"rtol {rtol:g}")
                    break
            else:
                rows[f"scipy {method} (compiled RHS)"] = (wall, nfev, err, "no rtol of the ladder matched")
        base = rows["tiprub rk43 (default)"][0]
        print(f"\n{label}: reference peak {target:.6g} ({ref.evaluations} evaluations)")
        for name, (wall, nfev, err, note) in rows.items():
            print(f"  {name:30s} {wall:7.2f} s  {nfev:7d} evaluations  peak {err:+.3%}  {wall / base:5.1f}x rk43's "
                  f"time  {note}")
        matched = rows["tiprub rk43 (matched)"][0]
        print(f"  at matched accuracy: DOP853 {rows['scipy DOP853 (compiled RHS)'][0] / matched:.1f}x, "
              f"LSODA {rows['scipy LSODA (compiled RHS)'][0] / matched:.0f}x the time of rk43")


if __name__ == "__main__":
    main(float(sys.argv[1]) if len(sys.argv) > 1 else 0.05)
