"""The transient's time step: the explicit method's stability limit on the kernel's own equations,
linearised with every blade tip on the case, and the resolution of the contact
(``Integrator.step = 'auto'``).

An explicit Runge-Kutta step h is stable for y' = lambda y while |R(h lambda)| <= 1 (``rk.Tableau``).
The fastest modes of a run are those of the equations the kernel integrates (per-blade coordinates,
so no multi-blade frequency shift), at the run's top speed, with every tip pressed on the case: the
eigenvalues of the Jacobian of ``rhs`` by central differences about the undeflected spinning rotor
whose tips all touch the case with the contact's tangent stiffness k_t (the case's, at the tip load
REFERENCE_TIP_LOAD for a Hertz law, plus the lining's), without friction. ``limit`` is the largest step
for which none of them grows by more than GROWTH over the run (``Tableau.stable_step``); the automatic
step is the round number (ROUND_STEPS) below SAFETY times that limit (a margin for the contact's nonlinearity) and a
STEPS_PER_CONTACT_PERIOD-th of the period of the disk on the case, 2 pi / omega_c with
omega_c^2 = k_s N / 2 / (M_D + N M_b), k_s the tangent of the stiffness the disk meets through a blade
(the case's in series with the blade's axial stiffness, ``ContactLaw.disk_stiffness``), so that the
impacts are resolved, not only survived (an error-controlled method's ceiling while a tip touches the
case: an ADAPTIVE_STEPS_PER_CONTACT_PERIOD-th, its error control resolving the impact within it). With
exact blades the tips themselves ring on the case (their
stretch in series with the case, the pressed kernel's fastest mode, 1.07e5 rad/s on the default
1e10 N/m case): the step also resolves that mode by STEPS_PER_TIP_PERIOD steps a period (at the
stability step, 5 a period, the transit-averaged contact load at 5 cm is 6 % low; at 10, 1 %) while
a tip touches the case. Off the case that mode does not exist: an error-controlled method's ceiling
there is ADAPTIVE_SAFETY times the stability limit of the kernel as it is (no tip touching at the
undeflected state; its fastest mode 4.9e4 1/s, the blades' bending and stretch), 9x the step on the
case for the default model. (The modal blade has no mode of its own on the case: the tips' springs
act on the heavy disk, omega_c above, and the two limits are equal to 2e-6 on the default model, so
only the pressed kernel's is computed.)"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.sparse.linalg as spla
from numba import njit

from ..contact import lining_stiffness_per_tip
from ..rk import Integrator
from ..rules import InputError
from .rhs import rhs
from .speed import CONSTANT_DECELERATION, TABLE
from .structures import ContactLaw, Kernel, RunState, SpeedLaw

#: tip load [N] at which a Hertz contact's tangent stiffness d F / d delta is taken
REFERENCE_TIP_LOAD = 2.0e7
#: steps per period of the disk on the case (the contact's resolution): a fixed step's, and an error-controlled
#: method's ceiling while a tip touches the case (its error control resolves the impact below that: at 5 cm
#: a 10th or a 20th of the period take the same steps, and the peak load moves by 0.02 % from a 50th)
STEPS_PER_CONTACT_PERIOD = 50
ADAPTIVE_STEPS_PER_CONTACT_PERIOD = 20
#: steps per period of an exact blade's tip ringing on the case (the pressed kernel's fastest mode)
STEPS_PER_TIP_PERIOD = 10
#: the fraction of the linear stability limit the automatic step keeps (and the central-difference rule's
#: long step off the case: at 0.73 and 0.88 of the free kernel's limit the exact blade's 5 cm run blew up in
#: the free run-down after the rub, at 0.44 it holds; ``benchmarks/implicit_probe.py --switch``)
SAFETY = 0.5
#: how long [s] after the last contact the central-difference rule takes its long step again: switching
#: between the two steps every few steps feeds the fastest modes (the variable-step rule is stable for each
#: step alone, not for their alternation) and blew up the exact blade's 5 cm run at 0.26 s while its tips
#: rub; 5 ms holds it through the rub (``benchmarks/implicit_probe.py --switch 6 3 1.2 0.005``)
CENTRAL_QUIET = 5.0e-3
#: the fraction of it an error-controlled method's ceiling keeps (its error control catches the contact's
#: nonlinearity, which the fixed step's margin is for)
ADAPTIVE_SAFETY = 0.9
#: the largest growth of any mode over a run that the step may cause (1 %)
GROWTH = 1.0e-2
#: how far the tips are pressed into the case for the Jacobian [m]
PRESS = 1.0e-5
#: state sizes beyond which only the largest eigenvalues are computed (ARPACK), and how many
DENSE_LIMIT, TOP_COUNT = 800, 24


@dataclass(frozen=True)
class StepChoice:
    """The step of a run [s] and what it was chosen from: the stability ``limit`` [s] of the method on
    the linearised equations with the tips on the case, their largest |lambda| [1/s], the contact
    frequency omega_c [rad/s], the step that resolves the contact [s], and whether it was chosen
    ('auto') or fixed."""

    step: float
    limit: float
    top_eigenvalue: float
    contact_frequency: float
    contact_step: float
    automatic: bool
    adaptive: bool = False
    stride: int = 1

    def metadata(self) -> dict:
        """The choice as plain data (status.json)."""
        return {"step": self.step, "automatic": self.automatic, "adaptive": self.adaptive,
                "stability_limit": self.limit, "top_eigenvalue": self.top_eigenvalue,
                "contact_frequency": self.contact_frequency, "contact_step": self.contact_step,
                "long_step": self.stride * self.step}


class StepTooLarge(InputError):
    """A fixed step beyond the method's stability limit for the model."""


def contact_tangent(law: ContactLaw, count: int, stiffness: float) -> float:
    """A tip's tangent contact stiffness [N/m] for a case law of the stiffness k = ``stiffness`` [N/m^e]:
    k, or for a Hertz law F = k delta^e its tangent e k^(1/e) F*^(1 - 1/e) at the tip load
    F* = REFERENCE_TIP_LOAD, plus the lining's: 2 K_rub / N while the tip skates, 2 tau c once it cuts
    (Eqs. 20, 23), whichever is the smaller."""
    e = law.case_exponent
    case = e * stiffness ** (1.0 / e) * REFERENCE_TIP_LOAD ** (1.0 - 1.0 / e)
    if count == 0:  # no blade row: no tip to touch the lining
        return case
    lining = min(lining_stiffness_per_tip(law.filler_stiffness, count), 2.0 * law.shear_strength * law.chord)
    return case + lining


def pressed(kernel: Kernel) -> Kernel:
    """The kernel with every tip pressed PRESS into the case by a linear contact of the tangent stiffness,
    no lining and no friction (the system whose Jacobian bounds the step)."""
    law = kernel.contact
    stiff = contact_tangent(law, kernel.blades.count, law.tip_stiffness)
    contact = law._replace(clearance=-PRESS, tip_stiffness=stiff, case_exponent=1.0, filler_stiffness=0.0,
                           filler_gap=0.5, friction_static=0.0, friction_dynamic=0.0)
    return kernel._replace(contact=contact)


def jacobian(kernel: Kernel, state: RunState, y: np.ndarray, t: float = 0.0) -> np.ndarray:
    """d(dy/dt)/dy of the lateral state (f, X, f', X') by central differences at y (theta and Omega held),
    with steps of 1e-8 max(1, |y_i|) (``central_differences``, compiled: 2 (2n) calls of ``rhs``)."""
    n = y.size - 2
    out = np.zeros((n, n))
    central_differences(kernel, state, np.ascontiguousarray(y, dtype=float), float(t), out)
    return out


@njit(cache=True)
def central_differences(kernel, state, y, t, out):
    """out[:, i] = (f(y + h e_i) - f(y - h e_i)) / 2h for the lateral components i, h = 1e-8 max(1, |y_i|).
    The two sides in one loop: one call site of the inlined right-hand side (``compiled.HOT_INLINE``)."""
    n = out.shape[0]
    f = np.zeros((2, y.size))
    z = np.empty((2, y.size))
    z[0], z[1] = y, y
    for i in range(n):
        h = 1e-8 * max(1.0, abs(y[i]))
        z[0, i], z[1, i] = y[i] + h, y[i] - h
        for side in range(2):
            rhs(t, z[side], f[side], kernel, state)
        z[0, i], z[1, i] = y[i], y[i]
        for r in range(n):
            out[r, i] = (f[0, r] - f[1, r]) / (2.0 * h)


def eigenvalues(matrix: np.ndarray) -> np.ndarray:
    """Every eigenvalue of ``matrix``, or for a large one the TOP_COUNT largest in magnitude (which
    bound the step of an explicit method)."""
    if matrix.shape[0] <= DENSE_LIMIT:
        return np.linalg.eigvals(matrix)
    return spla.eigs(matrix, k=TOP_COUNT, which="LM", return_eigenvectors=False)


def top_speed(law: SpeedLaw, speed: float, duration: float) -> float:
    """The highest spin [rad/s] of a run of ``duration`` [s] from ``speed`` [rad/s] under the speed law."""
    if law.kind == TABLE:
        return max(speed, float(np.max(law.table_speed)))
    if law.kind == CONSTANT_DECELERATION and law.deceleration < 0:
        return speed - law.deceleration * duration
    return speed


#: the round mantissas of an automatic step
ROUND_STEPS = (1.0, 1.2, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0)


def nice_floor(x: float) -> float:
    """The largest round number m x 10^k (m in ROUND_STEPS) not above x > 0, as a decimal number (5e-06, not
    4.9999999999999996e-06)."""
    k = math.floor(math.log10(x))
    return max(float(f"{m:g}e{p}") for p in (k - 1, k, k + 1) for m in ROUND_STEPS if float(f"{m:g}e{p}") <= x)


@dataclass(frozen=True)
class StepBasis:
    """What a run's step is chosen from: the eigenvalues [1/s] of the pressed kernel's Jacobian at the
    top speed, the contact frequency omega_c [rad/s], whether the tips ring on the case by
    themselves (exact blades: the fastest eigenvalue is their contact's) and then the eigenvalues of
    the kernel's own Jacobian, no tip touching (None otherwise)."""

    eigenvalues: np.ndarray
    contact_frequency: float
    tip_contact: bool = False
    free_eigenvalues: np.ndarray | None = None


def step_basis(kernel: Kernel, state: RunState, speed: float, lumped_mass: float) -> StepBasis:
    """The step basis of a kernel (with its own work arrays and state) at ``speed`` [rad/s], the disk and
    blades' mass ``lumped_mass`` [kg]."""
    n = kernel.shaft.centre.shape[1] + kernel.blades.count * kernel.blades.modes
    y = np.zeros(2 * n + 2)
    y[-1] = speed
    lam = eigenvalues(jacobian(pressed(kernel), state, y))
    law, count = kernel.contact, kernel.blades.count
    omega_c = math.sqrt(0.5 * count * contact_tangent(law, count, law.disk_stiffness) / lumped_mass)
    tips = bool(kernel.rods.active)
    free = eigenvalues(jacobian(kernel, state, y)) if tips and law.clearance > 0.0 else None
    return StepBasis(lam, omega_c, tips, free)


def central_stride(basis: StepBasis, integrator: Integrator, duration: float, step: float) -> int:
    """The central-difference rule's long step off the case, in steps of ``step`` [s] (1: none): with exact
    blades, whose tips ring on the case, the most steps within SAFETY x the rule's stability limit on the
    free kernel (no tip touching; ``loop.long_step_due`` takes it only off the case)."""
    if not integrator.tableau.second_order or basis.free_eigenvalues is None:
        return 1
    free = SAFETY * integrator.tableau.stable_step(basis.free_eigenvalues, duration, GROWTH)
    return max(1, int(free / step * (1.0 + 1e-12)))


def choose_step(basis: StepBasis, integrator: Integrator, duration: float, check: bool = True) -> StepChoice:
    """The step of a run: a fixed step, refused beyond the method's stability limit, or 'auto': the round
    number below SAFETY x the limit and a STEPS_PER_CONTACT_PERIOD-th of the contact period (with exact
    blades also a STEPS_PER_TIP_PERIOD-th of their tips' period on the case). For an error-controlled
    method the step is its ceiling: 'auto' is ADAPTIVE_SAFETY x the limit (and the exact blades' tip
    period), an ADAPTIVE_STEPS_PER_CONTACT_PERIOD-th of the contact period applying only while a tip
    touches the case; with exact blades the tip period and the pressed limit apply only while a tip
    touches, and off the case ADAPTIVE_SAFETY x the free kernel's limit. The central-difference rule
    (``rk.CentralDifference``) takes SAFETY x its own limit without the tips' period: it does not damp
    their ringing, and at 5.9 steps a period it keeps the exact blade's transit-averaged load within the
    load's numerical scatter (``benchmarks/implicit_probe.py``, docs/paper-notes.md, "Which rule, then");
    with exact blades its automatic step also has a long step off the case (``central_stride``).

    Args:
        basis: the eigenvalues and contact frequency (``step_basis``).
        integrator: the method and its step [s] or 'auto'.
        duration: the run's length [s] (the growth a weakly unstable method may cause over it).
        check: refuse (StepTooLarge, naming integrator.step and the limit) a fixed step beyond the limit.

    Returns:
        The ``StepChoice``."""
    limit = integrator.tableau.stable_step(basis.eigenvalues, duration, GROWTH)
    adaptive = integrator.adaptive
    per_period = ADAPTIVE_STEPS_PER_CONTACT_PERIOD if adaptive else STEPS_PER_CONTACT_PERIOD
    contact_step = (2.0 * math.pi / (per_period * basis.contact_frequency)
                    if basis.contact_frequency > 0 else math.inf)  # 0: no blade row, nothing to touch the case
    top = float(np.abs(basis.eigenvalues).max())
    if basis.tip_contact and not integrator.tableau.second_order:
        contact_step = min(contact_step, 2.0 * math.pi / (STEPS_PER_TIP_PERIOD * top))
    if integrator.automatic and adaptive:  # the ceiling; contact_step only while a tip touches the case
        step = ADAPTIVE_SAFETY * limit
        if basis.tip_contact:
            step = min(step, 2.0 * math.pi / (STEPS_PER_TIP_PERIOD * top))
            if basis.free_eigenvalues is not None:  # off the case: the kernel's own limit
                contact_step = min(contact_step, step)
                step = ADAPTIVE_SAFETY * integrator.tableau.stable_step(basis.free_eigenvalues, duration, GROWTH)
        return StepChoice(step, limit, top, basis.contact_frequency, contact_step, True, True)
    if integrator.automatic:
        step = nice_floor(min(SAFETY * limit, contact_step))
        return StepChoice(step, limit, top, basis.contact_frequency, contact_step, True,
                          stride=central_stride(basis, integrator, duration, step))
    step = float(integrator.step)
    if check and step > limit:
        raise StepTooLarge(
            f"integrator.step = {step!r}: beyond the stability limit {limit:.3g} s of {integrator.method} for this "
            f"model (its fastest mode |lambda| = {top:.4g} 1/s with the tips on the case); use integrator.step=auto "
            f"or a step <= {nice_floor(limit):.3g} s (debug.skip_step_check=true runs it anyway)", ["integrator.step"])
    return StepChoice(step, limit, top, basis.contact_frequency, contact_step, False, adaptive)
