"""Benchmark: the blade-loss transient (28 blades x 3 modes, 6 shaft modes) by the compiled fixed-step
integrator against scipy's solve_ivp (DOP853) on the same model, in one run.

Baselines: (a) DOP853 on the equations assembled from the fixed-frame matrices with NumPy
(``BladedRotor.parts`` per call: what a plain scipy script would do); (b) DOP853 calling our
compiled right-hand side. Accuracy is matched on the disk-centre trajectory.
Run: python benchmarks/bench_transient.py [simulated seconds, default 0.2]"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np
from hydra import compose, initialize_config_dir
from scipy.integrate import solve_ivp

from pipeline.stages.transient import simulate
from solvers import transient
from solvers.transient.reference import matrix_rhs

CONF = Path(__file__).resolve().parents[1] / "conf"


def config(overrides):
    with initialize_config_dir(config_dir=str(CONF), version_base="1.3"):
        return compose(config_name="config", overrides=overrides)


def numpy_rhs(br, model):
    """The plain-scipy right-hand side: the matrix model assembled per call (torque balance, no rub)."""
    unb, law = model.kernel.unbalance, model.kernel.speed
    unbalances = [(unb.residual_moment, unb.residual_angle, unb.axial_offset),
                  (unb.loss_moment, unb.loss_angle, unb.axial_offset)]

    def f(t, y):
        w = y[-1]
        wdot = -law.gas_coefficient * w * abs(w) / law.polar_inertia  # J dW/dt = -k W^2
        return matrix_rhs(br, y, wdot, unbalances)

    return f


def main(duration: float = 0.2) -> None:
    over = ["model.blade_modes=3", "model.shaft_modes=6", "clearance=100", "stage=transient",
            f"transient.duration={duration}", "transient.decimate=1"]
    cfg = config(over)
    simulate(config(over[:-2] + ["transient.duration=0.002"]), progress=False)  # compile (cached afterwards)
    t0 = time.perf_counter()
    sim = simulate(cfg, progress=False)
    res, br = sim.result, sim.bladed
    ours = time.perf_counter() - t0
    c_ours = res.disk_centre()
    y0 = res.state[0]
    tm = res.model
    n = tm.size
    results = {"compiled RK4 (ours)": (ours, 0.0, int(res.steps))}

    def compiled(t, y):
        return transient.rhs(tm, t, y)[0]

    for name, fun in (("DOP853 + NumPy matrices", numpy_rhs(br, tm)), ("DOP853 + compiled RHS", compiled)):
        t0 = time.perf_counter()
        sol = solve_ivp(fun, (0.0, float(res.time[-1])), y0, method="DOP853", rtol=1e-8, atol=1e-10, t_eval=res.time)
        el = time.perf_counter() - t0
        c = sol.y[: tm.ns].T @ tm.centre.T
        err = np.abs(c - c_ours).max() / np.abs(c_ours).max()
        results[name] = (el, err, int(sol.nfev))
    print(f"blade-loss transient, {duration} s simulated, {n} coordinates, one process")
    for name, (el, err, cnt) in results.items():
        print(f"  {name:28s} {el:8.2f} s   rel. difference of the disk orbit {err:.1e}   ({cnt} steps/evals)")
    base = results["DOP853 + NumPy matrices"][0]
    print(f"  speed-up against DOP853 + NumPy: {base / ours:.0f}x; against DOP853 + compiled RHS: "
          f"{results['DOP853 + compiled RHS'][0] / ours:.1f}x")
    for label, extra in (("default job", []), ("with speed.spin_reaction=true", ["speed.spin_reaction=true"])):
        full = config(["model.blade_modes=3", "stage=transient", *extra])
        t0 = time.perf_counter()
        simulate(full, progress=False)
        print(f"  {label} ({full.transient.duration} s simulated, clearance {full.clearance} cm): "
              f"{time.perf_counter() - t0:.2f} s")


if __name__ == "__main__":
    main(float(sys.argv[1]) if len(sys.argv) > 1 else 0.2)
