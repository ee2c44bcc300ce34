"""The exact blade against the modal blade, side by side in one run (docs/paper-notes.md, "The exact
blade"; not a test).

1. The 5 cm blade-loss run-down on both blade models: movement, peak contact load, first contact and its
   duration, the largest tip deflection, the blades past the rotating Euler load, the wall time per
   simulated second.
2. The exact blade's convergence at 5 cm: bending modes and points doubled, a second axial mode, the step's
   ceiling below half the contact's (5.9 us) everywhere, and the case 10 x stiffer (1e11 N/m, towards the
   rigid case).
3. The clearance study (1, 2, 5, 12 cm; README) on both models: Fig. 13's movement and load, Fig. 14's
   effective stiffness F / (movement - clearance), and the wall time of each model's four runs.
4. The numerical scatter of the exact blade's transit-averaged load at 5 cm: the error control's tolerance
   from 5e-4 to 2e-3 (a numerical setting alone) on the default case and on the 10x stiffer one, the spread
   of each case's loads and the case's effect on their mean against that spread.

Jobs run in parallel processes (2 by default). Run:
    OPENBLAS_NUM_THREADS=1 python benchmarks/exact_blade_study.py [--jobs N] [--part 1|2|3|4]"""

from __future__ import annotations

import sys
import time

import numpy as np
from convergence_table import config, jobs_option
from joblib import Parallel, delayed

from pipeline.stages.transient import simulate

EXACT = ["model.blade_model=exact"]
#: the error control's tolerances of part 4 (the default 1e-3 among them)
SCATTER_TOLERANCES = (5e-4, 7e-4, 1e-3, 1.4e-3, 2e-3)


def measure(label: str, overrides: list[str]) -> dict:
    """One 1.2 s run's numbers and its wall time [s] (the step's choice included)."""
    t0 = time.perf_counter()
    sim = simulate(config(overrides), progress=False)
    s, res = sim.summary(), sim.result
    wall = time.perf_counter() - t0
    beyond = s.disk_radial.value - s.clearance
    return {"label": label, "status": res.status, "step": res.step.step, "clearance": s.clearance,
            "movement": s.disk_radial.value, "load": s.contact_load.value,
            "transit": s.transit_contact_load.value, "transit_time": s.transit_contact_load.time,
            "first": s.first_contact_time,
            "duration": s.first_contact_duration, "deflection": s.max_tip_deflection,
            "euler": s.blades_beyond_critical_load, "stiffness": s.contact_load.value / beyond if beyond > 0 else 0.0,
            "wall": wall, "per_second": wall / float(res.time[-1])}


def run_all(runs: list[tuple[str, list[str]]], jobs: int) -> list[dict]:
    for base in ([], EXACT):  # compile both kernels once (cached afterwards)
        simulate(config([*base, "transient.duration=0.001"]), progress=False)
    return Parallel(n_jobs=jobs)(delayed(measure)(label, over) for label, over in runs)


def change(row: dict, base: dict, key: str) -> str:
    return "" if row is base or not base[key] else f" ({row[key] / base[key] - 1:+.1%})"


def table(rows: list[dict], relative: bool = True) -> str:
    base = rows[0]
    out = ["| run | step or ceiling [us] | movement [cm] | peak load [MN] | transit-averaged load [MN] | "
           "first contact [s] | its duration [ms] | max tip deflection [m] | blades past Euler | wall [s] | "
           "wall per simulated s |",
           "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        def c(key: str, row: dict = r) -> str:
            return change(row, base, key) if relative else ""

        out.append(f"| {r['label']} | {r['step'] * 1e6:.3g} | {r['movement'] * 100:.2f}{c('movement')} | "
                   f"{r['load'] / 1e6:.2f}{c('load')} | {r['transit'] / 1e6:.2f}{c('transit')} | "
                   f"{r['first']:.4f} | {r['duration'] * 1e3:.2f}{c('duration')} | "
                   f"{r['deflection']:.3f} | {r['euler']} | {r['wall']:.0f} | {r['per_second']:.1f} |")
    return "\n".join(out)


def clearance_table(rows: list[dict]) -> str:
    out = ["| model | clearance [cm] | movement [cm] | peak load [MN] | transit-averaged load [MN] | "
           "F / (movement - clearance) [MN/m] | max tip deflection [m] | wall [s] |", "|---" * 8 + "|"]
    for r in rows:
        out.append(f"| {r['label'].split(',')[0]} | {r['clearance'] * 100:g} | {r['movement'] * 100:.2f} | "
                   f"{r['load'] / 1e6:.2f} | {r['transit'] / 1e6:.2f} | {r['stiffness'] / 1e6:.1f} | "
                   f"{r['deflection']:.3f} | {r['wall']:.0f} |")
    totals = {model: sum(r["wall"] for r in rows if r["label"].startswith(model)) for model in ("modal", "exact")}
    out += [f"\n{model}: the four runs {total:.0f} s" for model, total in totals.items()]
    out.append(f"\nexact against modal: {totals['exact'] / totals['modal']:.2f}x")
    return "\n".join(out)


PARTS = {
    "1": [("modal (default)", []), ("exact", EXACT)],
    "2": [("exact (base)", EXACT),
          ("bending modes 12, points 24", [*EXACT, "model.exact_bending_modes=12", "model.exact_points=24"]),
          ("points 24", [*EXACT, "model.exact_points=24"]), ("axial modes 2", [*EXACT, "model.exact_axial_modes=2"]),
          ("step 2.5 us throughout (under half the contact ceiling)", [*EXACT, "integrator.step=2.5e-6"]),
          ("case 1e11 N/m", [*EXACT, "rub.case_stiffness=1e11"])],
    "3": [(f"{model}, {c} cm", [*over, f"clearance={c}"]) for model, over in (("modal", []), ("exact", EXACT))
          for c in (1, 2, 5, 12)],
    "4": [(f"case {case:g} N/m, tolerance {tol:g}", [*EXACT, f"rub.case_stiffness={case:g}",
                                                     f"integrator.tolerance={tol:g}"])
          for case in (1e10, 1e11) for tol in SCATTER_TOLERANCES],
}


def scatter_table(rows: list[dict]) -> str:
    """Part 4: each run's transit-averaged load and its time, then per case the loads' mean, spread (max -
    min) and standard deviation, and the stiffer case's mean against the default's."""
    out = ["| run | transit-averaged load [MN] | at [s] | raw peak load [MN] | movement [cm] |", "|---" * 5 + "|"]
    out += [f"| {r['label']} | {r['transit'] / 1e6:.3f} | {r['transit_time']:.4f} | {r['load'] / 1e6:.2f} | "
            f"{r['movement'] * 100:.3f} |" for r in rows]
    means = {}
    for case in ("1e+10", "1e+11"):
        loads = np.array([r["transit"] for r in rows if r["label"].startswith(f"case {case} ")])
        means[case] = loads.mean()
        out.append(f"\ncase {case} N/m: mean {loads.mean() / 1e6:.3f} MN, spread {np.ptp(loads) / loads.mean():.1%}, "
                   f"standard deviation {loads.std(ddof=1) / loads.mean():.1%} of the mean")
    out.append(f"\nthe 10x stiffer case's mean against the default's: {means['1e+11'] / means['1e+10'] - 1:+.1%}")
    return "\n".join(out)


def main(argv: list[str]) -> None:
    jobs, argv = jobs_option(argv)
    parts = [argv[argv.index("--part") + 1]] if "--part" in argv else list(PARTS)
    for part in parts:
        rows = run_all(PARTS[part], jobs)
        print(f"\npart {part}:")
        tables = {"3": clearance_table, "4": scatter_table}
        print(tables[part](rows) if part in tables else table(rows, relative=part == "2"))


if __name__ == "__main__":
    main(sys.argv[1:])
