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

CONF = Path(__file__).resolve().parents[1] / "conf"


def config(overrides):
    with initialize_config_dir(config_dir=str(CONF), version_base="1.3"):
        return compose(config_name="config", overrides=overrides)


def matrix_rhs(br, model):
    p_ = model.params
    n = br.index.size

    def f(t, y):
        q, qd, theta, w = y[:n], y[n:2 * n], y[2 * n], y[2 * n + 1]
        p = br.parts(theta)
        # torque balance without rub: J dW/dt = -k W^2
        wdot = -p_[transient.P_KGAS] * w * abs(w) / p_[transient.P_JP]
        m = p["mass"]
        c = p["damping"] + w * (p["gyroscopic"] + p["mass_rate"])
        k = p["stiffness"] + w**2 * (p["spin_stiffness"] + p["gyro_rate"]) + w * p["circulatory"] \
            + wdot * p["accel_stiffness"]
        force = w**2 * p["spin_load"] + wdot * p["accel_load"]
        for mr, ang in ((p_[transient.P_MR0], theta + p_[transient.P_PHI0]),
                        (p_[transient.P_MR], theta + p_[transient.P_PHI])):
            fu = mr * np.array([w**2 * np.cos(ang) - wdot * np.sin(ang), w**2 * np.sin(ang) + wdot * np.cos(ang)])
            force[: br.index.shaft] += br.ops.centre.T @ fu + p_[transient.P_OFFSET] * br.ops.slope.T @ fu
        return np.concatenate([qd, np.linalg.solve(m, force - c @ qd - k @ q), [w, wdot]])

    return f


def main(duration: float = 0.2) -> None:
    over = ["model.blade_modes=3", "model.shaft_modes=6", "clearance=100", "stage=transient",
            f"transient.duration={duration}", "transient.decimate=1"]
    cfg = config(over)
    simulate(config(over[:-2] + ["transient.duration=0.002"]), progress=False)  # compile (cached afterwards)
    t0 = time.perf_counter()
    res, rotor, disc, br = simulate(cfg, progress=False)
    ours = time.perf_counter() - t0
    c_ours = res.disk_centre()
    y0 = res.state[0]
    tm = res.model
    n = tm.size
    results = {"compiled RK4 (ours)": (ours, 0.0, int(res.steps))}

    def compiled(t, y):
        return transient.rhs(tm, t, y)[0]

    for name, fun in (("DOP853 + NumPy matrices", matrix_rhs(br, tm)), ("DOP853 + compiled RHS", compiled)):
        t0 = time.perf_counter()
        sol = solve_ivp(fun, (0.0, float(res.time[-1])), y0, method="DOP853", rtol=1e-8, atol=1e-10, t_eval=res.time)
        el = time.perf_counter() - t0
        c = sol.y[: tm.ns].T @ tm.sc.T
        err = np.abs(c - c_ours).max() / np.abs(c_ours).max()
        results[name] = (el, err, int(sol.nfev))
    print(f"blade-loss transient, {duration} s simulated, {n} coordinates, one process")
    for name, (el, err, cnt) in results.items():
        print(f"  {name:28s} {el:8.2f} s   rel. difference of the disk orbit {err:.1e}   ({cnt} steps/evals)")
    base = results["DOP853 + NumPy matrices"][0]
    print(f"  speed-up against DOP853 + NumPy: {base / ours:.0f}x; against DOP853 + compiled RHS: "
          f"{results['DOP853 + compiled RHS'][0] / ours:.1f}x")
    full = config(["model.blade_modes=3", "stage=transient"])
    t0 = time.perf_counter()
    simulate(full, progress=False)
    print(f"  default job ({full.transient.duration} s simulated, clearance {full.clearance} cm): "
          f"{time.perf_counter() - t0:.2f} s")


if __name__ == "__main__":
    main(float(sys.argv[1]) if len(sys.argv) > 1 else 0.2)
