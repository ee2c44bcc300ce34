"""The Python driver of the compiled transient: a run in chunks (progress, a partial result when
stopped), its result, the right-hand side for tests and baselines, and the steady initial state."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from ..bases import BladeBasis
from ..rk import Integrator
from ..system import BladedRotor
from .build import TransientModel, fresh, new_state
from .events import EVENT_KINDS, RUNNING, UNSTABLE, close_turns, disk_radius, leave_cell, track_peaks
from .inputs import RunOptions
from .plans import MAX_STEPS, Plan, TooManySteps, plan_of, steps_of  # noqa: F401 (re-exported)
from .rhs import rhs as compiled_rhs
from .stepping import StepChoice, choose_step, step_basis, top_speed
from .structures import Counters, Kernel, Peaks, Recorder, RunState, TipDiagnostics, new_peaks, tip_diagnostics

#: rows of the events table a run can hold
EVENT_CAPACITY = 20000
#: turning points of the disk-centre radius a run can hold (the first clear peak is found among them)
TURN_CAPACITY = 2_000_000


class TransientFailed(RuntimeError):
    """A run stopped by an exception (a signal, a failing callback): ``result`` holds the samples up
    to the last completed chunk, with status 'failed' and the cause as its reason."""

    def __init__(self, result: TransientResult):
        super().__init__(result.reason)
        self.result = result


@dataclass
class TransientResult:
    """Recorded samples (every ``decimate`` steps) and events of one run.

    time [s] (every ``decimate`` steps and the last); state (rows, 2n + 2): (f, X, f', X', theta [rad],
    Omega [rad/s]); tips: per-blade contact force [N], its filler part [N], cutting flag, tip
    deflection eta(L) [m], friction torque [N m], ploughing torque [N m], each (rows, N); bearing_load
    (rows, bearings) [N]; events: list of dicts (time [s], kind, index, value); peaks: the extremes over
    every step (``Peaks``); status 'ok' | 'diverged' | 'failed' (see TransientFailed); reason; steps
    taken (accepted); the lining's final wear per cell [m]; which bearings are still intact; the step
    and what it was chosen from (``stepping.StepChoice``; an error-controlled method's ceiling); the
    steps rejected by the error control and the right-hand-side evaluations of the run; the events that did
    not fit the store of ``EVENT_CAPACITY`` rows (the first ones are kept; the peaks do not depend on it)."""

    time: np.ndarray
    state: np.ndarray
    tips: TipDiagnostics
    bearing_load: np.ndarray
    events: list[dict]
    peaks: Peaks
    status: str
    reason: str
    steps: int
    wear: np.ndarray
    bearings_alive: np.ndarray
    step: StepChoice
    model: TransientModel = field(repr=False)
    rejected: int = 0
    evaluations: int = 0
    events_dropped: int = 0

    def shaft(self) -> np.ndarray:
        """(rows, n_s) shaft coordinates f."""
        return self.state[:, : self.model.ns]

    def disk_centre(self) -> np.ndarray:
        """(rows, 2) disk-centre displacement (u, v)(l) [m]."""
        return self.shaft() @ self.model.centre.T

    def bearing_displacement(self) -> np.ndarray:
        """(rows, bearings, 2) shaft displacement (u, v) at each bearing [m] (Fig. 8: v at bearing 3)."""
        return np.einsum("bik,tk->tbi", self.model.stations, self.shaft())

    def speed(self) -> np.ndarray:
        """(rows,) spin Omega [rad/s]."""
        return self.state[:, -1]

    def angle(self) -> np.ndarray:
        """(rows,) rotor angle theta [rad]."""
        return self.state[:, -2]


def bearing_loads(model: TransientModel, y: np.ndarray) -> np.ndarray:
    """Each bearing's load |S_i (u, v) + D_i (u', v')| at a state, every bearing intact.

    Args:
        model: the transient model.
        y: the state (f, X, f', X', theta, Omega).

    Returns:
        (bearings,) loads [N]."""
    brg = model.kernel.bearings
    n = model.size
    uv = brg.station @ y[: model.ns]
    uvd = brg.station @ y[n:n + model.ns]
    f = np.einsum("bij,bj->bi", brg.stiffness, uv) + np.einsum("bij,bj->bi", brg.damping, uvd)
    return np.hypot(f[:, 0], f[:, 1])


def rhs(model: TransientModel, t: float, y: np.ndarray, present: np.ndarray | None = None,
        alive: np.ndarray | None = None, wear: np.ndarray | None = None) -> tuple[np.ndarray, TipDiagnostics]:
    """dy/dt at a state and the tips' diagnostics there (for tests and baselines).

    Args:
        model: the transient model.
        t: time [s].
        y: the state (f, X, f', X', theta [rad], Omega [rad/s]).
        present: which blades are present (None: all).
        alive: which bearings are intact (None: all).
        wear: the lining's wear per cell [m] (None: none).

    Returns:
        (dy/dt, the ``TipDiagnostics`` per blade)."""
    kernel = fresh(model)
    state = new_state(kernel, present, alive, wear)
    out = np.zeros_like(y, dtype=float)
    compiled_rhs(t, np.ascontiguousarray(y, dtype=float), out, kernel, state)
    return out, state.tips


def recorder(model: TransientModel, rows: int, turns: int, ring: int) -> Recorder:
    """Empty storage for ``rows`` samples, ``turns`` turning points of the radius and the transit
    average's ring of ``ring`` loads."""
    bearings = model.stations.shape[0]
    return Recorder(time=np.zeros(rows), state=np.zeros((rows, 2 * model.size + 2)),
                    tips=tip_diagnostics(model.count, rows), bearing_load=np.zeros((rows, bearings)),
                    events=np.zeros((EVENT_CAPACITY, 4)),
                    peaks=new_peaks(model.count, bearings, min(turns, TURN_CAPACITY),
                                    model.kernel.contact.transit_time, ring))


def step_of(model: TransientModel, integrator: Integrator, duration: float, speed: float,
            check: bool = True) -> StepChoice:
    """The step of a run of ``model`` with ``integrator`` for ``duration`` [s] from the spin ``speed``
    [rad/s] (``stepping``): 'auto' chosen for the model, a fixed step refused beyond the method's
    stability limit unless ``check`` is False."""
    kernel = fresh(model)
    at = top_speed(kernel.speed, speed, duration)
    return choose_step(step_basis(kernel, new_state(kernel), at, model.lumped_mass), integrator, duration, check)


def start(model: TransientModel, kernel: Kernel, state: RunState, rec: Recorder, y: np.ndarray) -> None:
    """The first sample: the tips at the start, stored and taken into the extremes."""
    compiled_rhs(0.0, y, np.zeros(y.size), kernel, state)
    rec.time[0] = 0.0
    rec.state[0] = y
    for recorded, now in zip(rec.tips, state.tips):
        recorded[0] = now
    rec.bearing_load[0] = bearing_loads(model, y)
    rec.peaks.bearing_load[:] = rec.bearing_load[0]
    rec.peaks.bearing_displacement[:] = np.hypot(*(model.stations @ y[:model.ns]).T)
    track_peaks(0.0, y, kernel, state, rec.peaks)


def result_of(model: TransientModel, rec: Recorder, state: RunState, at: Counters, status: str,
              reason: str, step: StepChoice, plan: Plan) -> TransientResult:
    """The result from the recorder up to ``at``; the cells still being cut keep their groove."""
    for j in range(model.count):
        leave_cell(state, j)
    kept = min(at.events, rec.events.shape[0])
    events = [{"time": float(e[0]), "kind": EVENT_KINDS[int(e[1])], "index": int(e[2]), "value": float(e[3])}
              for e in rec.events[:kept]]
    tips = TipDiagnostics(*(a[:at.rows] for a in rec.tips))
    last = rec.state[at.rows - 1]
    close_turns(rec.peaks, rec.time[at.rows - 1], disk_radius(last, model.kernel), float(last[-1]))
    return TransientResult(time=rec.time[:at.rows], state=rec.state[:at.rows], tips=tips,
                           bearing_load=rec.bearing_load[:at.rows], events=events, peaks=rec.peaks, status=status,
                           reason=reason, steps=at.steps, wear=state.wear, bearings_alive=state.alive, step=step,
                           model=model, rejected=plan.rejected(), evaluations=plan.evaluations(at.steps),
                           events_dropped=at.events - kept)


def run(model: TransientModel, y0: np.ndarray, options: RunOptions, integrator: Integrator | None = None,
        progress: Callable[[float, float], None] | None = None, check_step: bool = True,
        choice: StepChoice | None = None) -> TransientResult:
    """Integrate from ``y0`` at t = 0, by fixed steps or error-controlled ones (``plans``).

    Args:
        model: from ``build``.
        y0: the initial state (f, X, f', X', theta [rad], Omega [rad/s]), e.g. ``steady_unbalance_state``.
        options: duration [s], decimation, divergence limit [m], bearing failure (``RunOptions``).
        integrator: the Runge-Kutta method, its step [s] or 'auto' and its tolerances (``rk.Integrator``;
            default RK4, 'auto').
        progress: called as progress(t, duration) [s] between chunks; an exception it raises (e.g. on
            SIGTERM) stops the run with ``TransientFailed`` holding the samples computed so far.
        check_step: refuse a fixed step beyond the method's stability limit (``stepping.StepTooLarge``).
        choice: the step ``step_of`` chose for these arguments, where the caller has it already (the
            pipeline's config check): not chosen again.

    Returns:
        The samples and events, and the step's choice (``result.step``); status 'ok', or 'diverged' when
        the disk-centre radius passed the limit (the run stops there). A numerical blow-up (a non-finite
        state, a tenfold jump of the radius in one step, an error-controlled step driven to nothing, or
        a divergence with a step beyond the stability limit) raises TransientFailed with the run so far,
        status 'failed'. The blade of ``Unbalances.removed_blade`` is removed by the kernel at the loss
        time."""
    integrator = integrator or Integrator()
    choice = choice or step_of(model, integrator, options.duration, float(y0[-1]), check_step)
    plan = plan_of(model, options, integrator, choice, float(y0[-1]))
    kernel = fresh(model)
    rec = recorder(model, plan.rows, plan.turns, plan.ring)
    state = new_state(kernel)
    y = np.array(y0, dtype=float)
    start(model, kernel, state, rec, y)
    at = Counters(time=0.0, steps=0, rows=1, events=0, status=RUNNING)
    try:
        for end in plan.chunk_ends():
            c = plan.advance(y, at, end, kernel, state, rec)
            at = Counters(time=c.time, steps=at.steps + c.steps, rows=c.rows, events=c.events, status=c.status)
            if progress is not None:
                progress(at.time, options.duration)
            if at.status != RUNNING:
                break
    except Exception as err:  # e.g. SIGTERM raised in the progress callback: keep what was computed
        raise TransientFailed(result_of(model, rec, state, at, "failed", f"{type(err).__name__}: {err}",
                                        choice, plan)) from err
    return ending(model, rec, state, at, choice, options, plan)


def ending(model: TransientModel, rec: Recorder, state: RunState, at: Counters, choice: StepChoice,
           options: RunOptions, plan: Plan) -> TransientResult:
    """The result of a run that ended by itself: ok, diverged, or (TransientFailed) numerically unstable."""
    if at.status == RUNNING:
        return result_of(model, rec, state, at, "ok", "", choice, plan)
    beyond = not choice.automatic and choice.step > choice.limit
    if at.status == UNSTABLE or beyond:
        why = ("a non-finite state, a tenfold jump of the disk-centre radius in one step or an error-controlled "
               "step driven to nothing" if at.status == UNSTABLE
               else f"the disk-centre radius beyond {plan.guards.divergence_limit:g} m")
        reason = (f"numerically unstable at t = {at.time:.6g} s: {why} with the step {choice.step:.3g} s (the "
                  f"stability limit of the linearised rotor with the tips on the case: {choice.limit:.3g} s)")
        raise TransientFailed(result_of(model, rec, state, at, "failed", reason, choice, plan))
    return result_of(model, rec, state, at, "diverged", f"disk-centre radius beyond {plan.guards.divergence_limit:g} m",
                     choice, plan)


def steady_unbalance_state(br: BladedRotor, speed: float, moment: float, phase: float = 0.0,
                           axial_offset: float = 0.0) -> np.ndarray:
    """The initial state y0 = (f, X, f', X', theta = 0, Omega): the exact steady response to a rotating
    unbalance at constant speed (Eq. 47), solved in multi-blade coordinates where the bladed rotor is
    time-invariant (N >= 3 identical blades, isotropic rotor), then mapped to the blades (none: the
    shaft-disk model).

    Args:
        br: the bladed rotor.
        speed: the spin Omega [rad/s].
        moment: the unbalance m_r [kg m].
        phase: its angle at t = 0 [rad].
        axial_offset: where it acts, from the disk centre [m].

    Returns:
        The state y0."""
    from ..modal import unbalance_response
    from ..multiblade import transform

    n = br.index.size
    y0 = np.zeros(2 * n + 2)
    y0[-1] = speed
    if moment == 0.0 or speed == 0.0:
        return y0
    lm = br.linear_model("coleman", 0.0)
    p_hat = unbalance_response(lm, np.array([speed]), moment, phase, axial_offset)[0]
    if br.index.count == 0:  # no blade row: the shaft-disk model, time-invariant as it is
        t0, t1 = np.eye(n), np.zeros((n, n))
    else:
        t0 = transform(br.index.shaft, br.index.per_blade, br.index.count, 0.0, 0)
        t1 = transform(br.index.shaft, br.index.per_blade, br.index.count, 0.0, 1)
    p0, pd0 = p_hat.real, (1j * speed * p_hat).real
    y0[:n] = t0 @ p0
    y0[n:2 * n] = t0 @ pd0 + speed * (t1 @ p0)
    return y0


def exact_initial_state(model: TransientModel, br: BladedRotor, basis: BladeBasis, y_modal: np.ndarray) -> np.ndarray:
    """The exact blades' initial state from the modal one (e.g. ``steady_unbalance_state``): the shaft's
    coordinates and rates as they are; each blade at its centrifugal equilibrium at the state's spin
    (``exact_blade_statics.equilibrium``) plus its modal deflection eta = sum X_n Y_n carried over as the
    angle psi = eta' (least squares on the blade's points), and its rate likewise.

    Args:
        model: the exact-blade transient model (``build(..., rod=...)``).
        br: the bladed rotor of ``y_modal``.
        basis: its blade basis Y_n.
        y_modal: (f, X, f', X', theta, Omega) of the modal blades.

    Returns:
        (f, q, f', q', theta, Omega) of the exact blades."""
    from ..exact_blade_statics import equilibrium

    rod, ns, nm, count = model.rod, br.index.shaft, br.index.per_blade, br.index.count
    n_modal, n = br.index.size, model.size
    fit = np.linalg.pinv(rod.angle) @ basis.evaluate(rod.nodes, 1).T  # (n_a, n_modal): psi coefficients of Y_n'
    rest = equilibrium(rod, float(y_modal[-1])).q
    y = np.zeros(2 * n + 2)
    y[:ns], y[n:n + ns] = y_modal[:ns], y_modal[n_modal:n_modal + ns]
    for j in range(count):
        x = y_modal[ns + j * nm: ns + (j + 1) * nm]
        xd = y_modal[n_modal + ns + j * nm: n_modal + ns + (j + 1) * nm]
        base = ns + j * rod.size
        y[base:base + rod.size] = rest
        y[base:base + rod.angle_count] += fit @ x
        y[n + base:n + base + rod.angle_count] = fit @ xd
    y[-2:] = y_modal[-2:]
    return y
