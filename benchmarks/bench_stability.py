"""Benchmark: a 40 x 40 stability map (speed x internal damping ratio) of the default bladed rotor
(multi-blade coordinates), and the per-point cost. Run: python benchmarks/bench_stability.py [jobs]
(jobs > 1 splits the parameter values over processes with joblib)."""

from __future__ import annotations

import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
from hydra import compose, initialize_config_dir

from pipeline.build import discretisation_from, linear_model, rotor_from
from pipeline.stages.stability import rotor_with
from solvers import stability

CONF = Path(__file__).resolve().parents[1] / "conf"


def column(zeta: float, speeds: np.ndarray) -> np.ndarray:
    with initialize_config_dir(config_dir=str(CONF), version_base="1.3"):
        cfg = compose(config_name="config")
    rotor = rotor_with(rotor_from(cfg), "internal_damping_ratio", zeta)
    model = linear_model(rotor, replace(discretisation_from(cfg), blade_angles="coleman"))
    return stability.track(lambda w: model, speeds, 8).min_all


def main(jobs: int = 1) -> None:
    speeds = np.linspace(0.0, 4000.0, 40) * np.pi / 30
    zetas = np.linspace(0.0, 0.02, 40)
    t0 = time.perf_counter()
    if jobs > 1:
        from joblib import Parallel, delayed

        cols = Parallel(n_jobs=jobs)(delayed(column)(z, speeds) for z in zetas)
    else:
        cols = [column(z, speeds) for z in zetas]
    el = time.perf_counter() - t0
    dmin = np.array(cols)
    print(f"40 x 40 map (speed x zeta), {jobs} process(es): {el:.1f} s, {1e3 * el / dmin.size:.1f} ms per point; "
          f"unstable points: {(dmin < -1e-9).sum()}")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 1)
