"""How a run is stepped: fixed steps in chunks of a step count (``loop.integrate``; the central-difference
rule's ``loop.integrate_central``), or error-controlled
steps in chunks of simulated time that end on sample times (``adaptive.integrate_adaptive``); the
storage each needs and the step count it may take."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..rk import Integrator
from ..rules import InputError
from .adaptive import ACCEPTED, EVALUATIONS, REJECTED, Stepper, integrate_adaptive, new_control
from .build import TransientModel
from .inputs import RunOptions
from .loop import EVALUATIONS as CENTRAL_EVALUATIONS
from .loop import (
    CentralStepper,
    FixedStepper,
    central_stepper,
    fixed_stepper,
    integrate,
    integrate_central,
)
from .stepping import CENTRAL_QUIET, StepChoice, nice_floor, top_speed
from .structures import Counters, Guards, Kernel, Recorder, RunState

#: the most steps a run may take (a model that asks for more, e.g. a case stiffness of 1e15 N/m, is refused)
MAX_STEPS = 20_000_000
#: loads an error-controlled run's transit-average ring holds at least (the window in its shortest steps)
ADAPTIVE_RING = 4096


class TooManySteps(InputError):
    """A run whose step (chosen for the model, or fixed) would take more than MAX_STEPS steps."""


def steps_of(options: RunOptions, step: float) -> int:
    """The run's step count round(duration / step) for a ``step`` [s]; ValueError for a run of no step
    or a decimation beyond the step count (nothing would be recorded but the start); TooManySteps for a
    run of more than MAX_STEPS steps (days of wall time: a model far stiffer than a rotor's)."""
    nsteps = int(round(options.duration / step))
    if nsteps > MAX_STEPS:
        raise TooManySteps(
            f"transient.duration = {options.duration!r} s with a step of {step:.3g} s is {nsteps:.3g} steps, beyond "
            f"{MAX_STEPS:.0e}: the model's fastest mode needs that step (a stiffer case, rub.case_stiffness, or "
            f"bearing asks for a smaller one); shorten the run or soften the stiffest part",
            ["transient.duration", "integrator.step"])
    if nsteps < 1:
        raise ValueError(f"duration = {options.duration!r} s and step = {step!r} s: a run of no step")
    if options.decimate > nsteps:
        raise ValueError(f"decimate = {options.decimate!r}: beyond the run's {nsteps} steps")
    return nsteps


def guards_of(model: TransientModel, options: RunOptions, step: float, nsteps: int) -> Guards:
    radius = options.divergence_radius(float(model.kernel.blades.tip_radius))
    return Guards(step=step, steps=nsteps, decimate=int(options.decimate), divergence_limit=radius,
                  bearing_failure=bool(options.bearing_failure))


@dataclass
class FixedPlan:
    """Fixed steps of ``guards.step`` [s], ``nsteps`` of them, in kernel calls of ``per_chunk`` steps (a
    multiple of the decimation)."""

    guards: Guards
    stepper: FixedStepper
    nsteps: int
    per_chunk: int
    rows: int
    turns: int
    ring: int

    def chunk_ends(self) -> list[int]:
        return [*range(self.per_chunk, self.nsteps, self.per_chunk), self.nsteps]

    def advance(self, y: np.ndarray, at: Counters, end: int, kernel: Kernel, state: RunState,
                rec: Recorder) -> Counters:
        return integrate(y, at, end - at.steps, self.stepper, kernel, state, rec, self.guards)

    def rejected(self) -> int:
        return 0

    def evaluations(self, steps: int) -> int:
        return steps * self.stepper.tableau.b.shape[0]


@dataclass
class CentralPlan(FixedPlan):
    """Fixed central-difference steps (``stepper``: a ``loop.CentralStepper``), as ``FixedPlan``."""

    stepper: CentralStepper

    def advance(self, y: np.ndarray, at: Counters, end: int, kernel: Kernel, state: RunState,
                rec: Recorder) -> Counters:
        return integrate_central(y, at, end - at.steps, self.stepper, kernel, state, rec, self.guards)

    def evaluations(self, steps: int) -> int:
        return int(self.stepper.clock[CENTRAL_EVALUATIONS])  # one a step, a long step taken again twice, the start's


@dataclass
class AdaptivePlan:
    """Error-controlled steps (``stepper``: the pair, its control and work arrays) to ``duration`` [s],
    in kernel calls that end at the first step past each multiple of ``chunk`` [s]."""

    guards: Guards
    stepper: Stepper
    duration: float
    chunk: float
    rows: int
    turns: int
    ring: int

    def chunk_ends(self) -> list[float]:
        count = max(1, math.ceil(self.duration / self.chunk - 1e-9))
        return [k * self.chunk for k in range(1, count)] + [self.duration]

    def advance(self, y: np.ndarray, at: Counters, end: float, kernel: Kernel, state: RunState,
                rec: Recorder) -> Counters:
        return integrate_adaptive(y, at, end, kernel, state, rec, self.guards, self.stepper)

    def rejected(self) -> int:
        return int(self.stepper.control.stats[REJECTED])

    def evaluations(self, steps: int) -> int:
        return int(self.stepper.control.stats[EVALUATIONS])

    @property
    def accepted(self) -> int:
        return int(self.stepper.control.stats[ACCEPTED])


Plan = FixedPlan | CentralPlan | AdaptivePlan


def fixed_plan(model: TransientModel, options: RunOptions, integrator: Integrator, choice: StepChoice) -> FixedPlan:
    nsteps = steps_of(options, choice.step)
    per_chunk = max(1, -(-nsteps // max(options.chunks, 1)))
    per_chunk = max(options.decimate, (per_chunk // options.decimate) * options.decimate)
    size = 2 * model.size + 2
    central = integrator.tableau.second_order
    kind = CentralPlan if central else FixedPlan
    return kind(guards=guards_of(model, options, choice.step, nsteps),
                stepper=(central_stepper(size, choice.stride, CENTRAL_QUIET) if central
                         else fixed_stepper(integrator.tableau.arrays(), size)),
                nsteps=nsteps, per_chunk=per_chunk, rows=nsteps // options.decimate + 2, turns=nsteps + 2,
                ring=int(model.kernel.contact.transit_time / choice.step) + 3)


def tolerance_scale(model: TransientModel, atol: float, speed: float) -> np.ndarray:
    """Each state component's absolute tolerance: ``atol`` [m] for the displacements, atol x ``speed``
    [rad/s] for their rates, atol / R for the rotor angle [rad] and atol x speed / R for the spin
    [rad/s] (R the tip radius)."""
    n = model.size
    radius = float(model.kernel.blades.tip_radius)
    return np.concatenate([np.full(n, atol), np.full(n, atol * speed), [atol / radius, atol * speed / radius]])


def adaptive_plan(model: TransientModel, options: RunOptions, integrator: Integrator, choice: StepChoice,
                  speed: float) -> AdaptivePlan:
    """Samples every decimate ceilings (rounded down to a round number, ``stepping.nice_floor``), by dense
    output; kernel calls of about duration / chunks."""
    ceiling = choice.step
    estimate = steps_of(options, min(ceiling, choice.contact_step))  # at most: the whole run on the case
    interval = min(nice_floor(options.decimate * ceiling), options.duration)
    samples = math.ceil(options.duration / interval - 1e-9)
    chunk = interval * max(1, round(samples / max(options.chunks, 1)))
    top = max(top_speed(model.kernel.speed, speed, options.duration), 1.0)
    control = new_control(integrator.tolerance, tolerance_scale(model, integrator.absolute_tolerance, top), ceiling,
                          choice.contact_step, interval, options.duration, integrator.tableau.embedded_order)
    tableau = integrator.tableau.arrays()
    stepper = Stepper(tableau, control, np.zeros((tableau.b.shape[0] + 2, 2 * model.size + 2)))
    return AdaptivePlan(guards=guards_of(model, options, ceiling, estimate), stepper=stepper, duration=options.duration,
                        chunk=chunk, rows=samples + 3, turns=4 * estimate + 2,
                        ring=max(int(model.kernel.contact.transit_time / min(ceiling, choice.contact_step)) + 3,
                                 ADAPTIVE_RING))


def plan_of(model: TransientModel, options: RunOptions, integrator: Integrator, choice: StepChoice,
            speed: float) -> Plan:
    """The plan of a run from the spin ``speed`` [rad/s] with the step (or ceiling) of ``choice``."""
    if integrator.adaptive:
        return adaptive_plan(model, options, integrator, choice, speed)
    return fixed_plan(model, options, integrator, choice)
