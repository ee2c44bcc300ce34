"""How fast could the exact blade's default transient be with an explicit rule? (issue 15's speed items;
docs/paper-notes.md, "The exact blade: the speed floor"; not a test.)

One run each, side by side: the 5 cm default case over ``seconds`` (default 1.2) on the exact blade under
the central-difference rule (``integrator=cd``, one evaluation a step, the cheapest rule that holds the
impact: ``implicit_probe.py``) and on the modal blade under its default rk43. From the exact run:

- the time with a tip on the case, T_c: the union over the tips of their contact intervals (the events
  table, at every step), and the number of separate contacts;
- the cost of a step c [s]: the run's wall time over its evaluations (one a step: the evaluation and the
  step's events);
- the step limits of the rule (``stepping``, the run's own linearisation): on the case (every tip pressed,
  the tips' ringing on the case) h_c, and off it (the blades' own fastest mode) h_f.

The floor is the wall time of a run whose step control knew when each tip touches and stepped at the
stability limit itself both on and off the case (no margin; the product keeps half of it):

    wall_min = c (T_c / h_c + (T - T_c) / h_f),

printed per simulated second beside the issue's targets: 1.0 s per simulated second, and twice the modal
blade's wall time. The evaluation cost below which the floor would meet them is printed too.

Run:
    OPENBLAS_NUM_THREADS=1 python benchmarks/exact_blade_floor.py [seconds, default 1.2]"""

from __future__ import annotations

import sys
import time

import numpy as np
from convergence_table import config

from pipeline.build import transient_setup_from
from pipeline.stages.transient import simulate
from solvers.rk import CD
from solvers.transient.build import fresh, new_state
from solvers.transient.stepping import GROWTH, step_basis, top_speed

EXACT = ["model.blade_model=exact", "integrator=cd"]


def contact_time(events: list[dict], end: float) -> tuple[float, int]:
    """The time [s] with at least one tip on the case (the union of the tips' contact intervals) and the
    number of its separate stretches, from the events table (``contact_start`` / ``contact_end`` per tip)."""
    marks = sorted((e["time"], 1 if e["kind"] == "contact_start" else -1) for e in events
                   if e["kind"] in ("contact_start", "contact_end"))
    touching, total, stretches, since = 0, 0.0, 0, 0.0
    for t, change in marks:
        if touching == 0 and change > 0:
            since, stretches = t, stretches + 1
        touching += change
        if touching == 0 and change < 0:
            total += t - since
    if touching > 0:
        total += end - since
    return total, stretches


def limits(overrides: list[str]) -> tuple[float, float]:
    """The central-difference rule's stability limits [s] on the case (every tip pressed) and off it (the
    kernel as it is), over the run (``stepping.step_basis``, ``Tableau.stable_step``)."""
    setup = transient_setup_from(config(overrides))
    kernel = fresh(setup.model)
    duration = setup.options.duration
    speed = top_speed(kernel.speed, float(setup.initial_state()[-1]), duration)
    basis = step_basis(kernel, new_state(kernel), speed, setup.model.lumped_mass)
    return (CD.stable_step(basis.eigenvalues, duration, GROWTH),
            CD.stable_step(basis.free_eigenvalues, duration, GROWTH))


def timed(overrides: list[str]):
    t0 = time.perf_counter()
    sim = simulate(config(overrides), progress=False)
    return sim.result, time.perf_counter() - t0


def main(seconds: float = 1.2) -> None:
    span = [f"transient.duration={seconds}"]
    for over in (EXACT, []):  # compile (or load) both kernels first
        simulate(config([*over, "transient.duration=0.002"]), progress=False)
    exact, exact_wall = timed([*EXACT, *span])
    modal, modal_wall = timed(span)
    on_case, stretches = contact_time(exact.events, seconds)
    h_c, h_f = limits([*EXACT, *span])
    cost = exact_wall / exact.evaluations
    steps_min = on_case / h_c + (seconds - on_case) / h_f
    floor = cost * steps_min / seconds
    target = min(1.0, 2.0 * modal_wall / seconds)
    print(f"exact blade, cd: {exact.evaluations} evaluations, steps of {exact.step.step:.3g} s and "
          f"{exact.step.stride * exact.step.step:.3g} s off the case, {exact_wall:.1f} s wall "
          f"({exact_wall / seconds:.1f} s per simulated s), {cost * 1e6:.0f} us a step; status {exact.status}")
    print(f"modal blade, rk43: {modal.evaluations} evaluations, {modal_wall:.2f} s wall "
          f"({modal_wall / seconds:.2f} s per simulated s)")
    if exact.events_dropped:
        print(f"(the events table dropped {exact.events_dropped} events: the contact time below is a lower bound)")
    print("| quantity | value |")
    print("|---|---|")
    print(f"| time with a tip on the case T_c | {on_case:.3f} s of {seconds:g} s ({on_case / seconds:.0%}), "
          f"{stretches} stretches |")
    print(f"| cd stability limit on the case h_c / off it h_f | {h_c * 1e6:.1f} / {h_f * 1e6:.1f} us |")
    print(f"| steps at the limits, T_c / h_c + (T - T_c) / h_f | {steps_min:.0f} (the run: {exact.evaluations}) |")
    print(f"| floor at today's cost of a step | {floor:.2f} s per simulated s |")
    print(f"| target: min(1.0, 2 x modal) | {target:.2f} s per simulated s |")
    print(f"| cost of a step that would meet the target at the floor | {target * seconds / steps_min * 1e6:.0f} us "
          f"(today {cost * 1e6:.0f} us, {cost / (target * seconds / steps_min):.1f}x that) |")
    assert np.isfinite(floor)


if __name__ == "__main__":
    main(float(sys.argv[1]) if len(sys.argv) > 1 else 1.2)
