"""Blade-loss run-down transient of the bladed rotor with tip rub (Eq. 46, Sections 3-4, 7.2).

The equations are those of ``coupling`` with the blade angles theta_j(t) = theta(t) + 2 pi j / N
exact, written per blade in closed form (``lateral``), with the tips' contact with the case and its
lining (``contacts``), the spin-speed law (``speed``), the post-step events (``events``) and an
explicit fixed-step Runge-Kutta loop over a Butcher tableau (``loop``, ``solvers.rk``), compiled with
numba. ``reference`` holds the same equations assembled from the fixed-frame matrices with NumPy,
the second method the kernel is checked against.

    inputs     RubCase, SpeedProfile, RunOptions, BladeLoss (config sections), Unbalances
    build      the kernel's arrays (``structures``) from the bladed rotor: build() -> TransientModel
    stepping   the step: the method's stability limit on the linearised rotor with the tips on the case
    run        run() -> TransientResult; rhs(); steady_unbalance_state()
    summary    the peaks and events of a result (Figs. 9-15)

Typical use::

    model = build(br, rotor, case, speed, unbalances_of(loss, rotor))
    y0 = steady_unbalance_state(br, rotor.speed, loss.initial_unbalance(rotor), rotor.unbalance.phase,
                                rotor.unbalance.axial_offset)
    result = run(model, y0, RunOptions(duration=1.2), Integrator(step="auto"))  # result.step: the step chosen
"""

from ..rk import RK4, RK6, TABLEAUX, Integrator, Tableau
from .build import TransientModel, build, rotor_polar_inertia
from .events import EVENT_KINDS
from .inputs import SPEED_PROFILES, BladeLoss, RubCase, RunOptions, SpeedProfile, Unbalances, lost_blade, unbalances_of
from .run import (
    TransientFailed,
    TransientResult,
    bearing_loads,
    exact_initial_state,
    rhs,
    run,
    steady_unbalance_state,
    step_of,
)
from .stepping import StepChoice, StepTooLarge, choose_step
from .structures import TipDiagnostics
from .summary import LINEAR_BLADE_LIMIT, Peak, RunSummary, summarise

__all__ = [
    "BladeLoss", "EVENT_KINDS", "Integrator", "LINEAR_BLADE_LIMIT", "Peak", "RK4", "RK6", "RubCase", "RunOptions",
    "RunSummary", "SPEED_PROFILES", "SpeedProfile", "StepChoice", "StepTooLarge", "TABLEAUX", "Tableau",
    "TipDiagnostics", "TransientFailed", "TransientModel", "TransientResult", "Unbalances", "bearing_loads", "build",
    "choose_step", "exact_initial_state", "lost_blade", "rhs", "rotor_polar_inertia", "run", "steady_unbalance_state",
    "step_of", "summarise", "unbalances_of",
]
