"""The inputs of the blade-loss transient, one dataclass per config section or group, each with the
rules of its fields (``solvers.rules``); SI values (a config in rpm or degrees is converted by the
field's scale).

    conf/rub/*.yaml       RubCase        the case and its lining, the contact and friction laws
    conf/speed/*.yaml     SpeedProfile   the spin-speed law (Eq. 25)
    transient.*           RunOptions     duration, output decimation, guards
                          BladeLoss      when and where the blade goes, the residual unbalance
    conf/integrator/      rk.Integrator  method and step

``Unbalances`` is what the kernel takes of the blade loss: explicit moments and angles, derived from a
``BladeLoss`` and the rotor by ``unbalances_of`` (or set directly, e.g. in tests)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..params import Rotor
from ..rules import DEG, RPM, Choice, Either, Flag, ListOf, Number, Text, check, param

#: the tip's reach on the case: the complete second-order position, or the paper's gap (blade_kinematics)
TIP_POSITIONS = ("complete", "paper")
#: spin-speed laws (SpeedProfile.kind), in the kernel's numbering
SPEED_PROFILES = ("constant", "constant_deceleration", "exponential", "table", "torque_balance")


@dataclass(frozen=True)
class RubCase:
    """The rigid case, the lining on it, and the contact and friction laws of a blade tip.

    clearance [m] radial gap from the tip radius R to the case (the config's top-level ``clearance``
    [cm]); contact with the case through its local stiffness at one tip, F = k delta^e + c delta' with
    k = ``case_stiffness`` (e = ``case_exponent``: 1 linear, 1.5 Hertz, the paper's concluding remark;
    c = ``case_damping``). The default k = 1e10 N/m is the indentation stiffness of a titanium case
    under the blade's tip section, Boussinesq's flat punch 2 a E_c / (1 - nu_c^2) with a = sqrt(A_b / pi)
    = 4.0 cm, E_c = 110 GPa, nu_c = 0.32 (9.8e9 N/m); the case's global deflection (shell, ring) is left
    out, and a stiffer k tends to the rigid case. The exact blade meets it through its own axial
    stiffness; the modal blade, inextensible, through k in series with E_b A_b / L (5.85e8 N/m for the
    paper's blade) when ``blade_compliance`` (linear law only). A filler lining of total stiffness K_rub on the case
    whose surface lies ``filler_gap`` from the tips (negative: interference, every tip in contact, the
    360 deg rub), each tip seeing 2 K_rub / N (``contact.lining_stiffness_per_tip``: K_rub for a full circle,
    Eq. 20); the tip skates on it while 2 K_rub / N < 2 tau c and cuts it (force 2 tau c delta, wear,
    ploughing torque Eq. 23) otherwise, c the blade chord (``params.Blades.chord``); Coulomb friction
    mu(v) from mu_static to mu_dynamic over the Stribeck velocity, regularised by tanh(v / v_eps);
    the lining's wear kept in ``wear_bins`` circumferential cells. ``tip_position`` is the tip's reach
    on the case and the loads that follow from it: 'complete', the second-order position of the tip of
    the deflected blade on the displaced, tilted disk against the circular case, with the normal force's
    and the friction's moments on the disk and on the spin, or 'paper', the paper's gap c . e_r -
    1/2 int eta'^2 with the forces at the disk centre (``blade_kinematics``). Without ``casing`` there is
    no case at all (rub=none: the tips never touch; the clearance unused)."""

    clearance: float = param(0.05, Number("m", ge=0), config=False)
    name: str = param("air_gap", Text())
    filler_stiffness: float = param(0.0, Number("N/m", ge=0))
    filler_gap: float = param(0.0, Number("m", ge=-0.05, le=0.5))
    shear_strength: float = param(5.0e6, Number("Pa", gt=0))
    filler_density: float = param(500.0, Number("kg/m^3", ge=0))
    friction_static: float = param(0.1, Number("-", ge=0))
    friction_dynamic: float = param(0.01, Number("-", ge=0))
    friction_velocity: float = param(0.1, Number("m/s", gt=0))
    stribeck_velocity: float = param(1.0, Number("m/s", gt=0))
    case_stiffness: float = param(1.0e10, Number("N/m^e", gt=0))
    case_exponent: float = param(1.0, Number("-", ge=1, le=2))
    case_damping: float = param(0.0, Number("N s/m", ge=0))
    blade_compliance: bool = param(True, Flag())
    wear_bins: int = param(360, Number("-", ge=1, le=100000, integer=True))
    tip_position: str = param("complete", Choice(TIP_POSITIONS))
    casing: bool = param(True, Flag())

    def __post_init__(self) -> None:
        check(self)
        Number("m", ge=0).check("clearance", self.clearance)

    @property
    def reach(self) -> float:
        """How far the tips reach before they touch the case [m]: the clearance, or inf without a ``casing``
        (rub=none: no case at all, the tips never touch)."""
        return self.clearance if self.casing else float("inf")

    def relations(self):
        return [(self.friction_dynamic <= self.friction_static,
                 f"friction_dynamic = {self.friction_dynamic!r}: must be <= friction_static = "
                 f"{self.friction_static!r} [-]", ("friction_dynamic", "friction_static"))]


@dataclass(frozen=True)
class SpeedProfile:
    """The spin-speed law Omega(t).

    ``constant``; ``constant_deceleration`` at ``deceleration`` [rad/s^2; config rpm/s] (> 0 slows
    down, < 0 accelerates); ``exponential``: dOmega/dt = -Omega / ``time_constant`` [s]; ``table``:
    piecewise-linear Omega(t) through (``table_time`` [s], ``table_speed`` [rad/s; config rpm]);
    ``torque_balance``: J dOmega/dt = ``drive_torque`` - gas - friction and ploughing torques (Eq. 25),
    the gas (fan load) torque ``gas_torque`` [N m] at the operating speed, scaling as Omega^2, J the
    rotor's polar inertia; with ``spin_reaction`` the unbalances' reaction on the spin,
    - sum_k m_k e_t . (c'' + offset phi''), joins the torques (not in the paper; the blades' and the
    disk tilt's own reactions, quadratic in the lateral motion, are left out). The run-down stops
    decelerating at ``min_speed`` [rad/s; config rpm]."""

    kind: str = param("torque_balance", Choice(SPEED_PROFILES))
    deceleration: float = param(1000.0 * RPM, Number("rpm/s"), scale=RPM)
    time_constant: float = param(1.0, Number("s", gt=0))
    table_time: tuple[float, ...] = param((0.0, 1.0), ListOf(Number("s", ge=0), min_len=2))
    table_speed: tuple[float, ...] = param((3000.0 * RPM, 2000.0 * RPM), ListOf(Number("rpm", ge=0), min_len=2),
                                           scale=RPM)
    gas_torque: float = param(1.5e5, Number("N m", ge=0))
    drive_torque: float = param(0.0, Number("N m"))
    min_speed: float = param(0.0, Number("rpm", ge=0), scale=RPM)
    spin_reaction: bool = param(True, Flag())

    def __post_init__(self) -> None:
        check(self)

    def relations(self):
        tt, ts = self.table_time, self.table_speed
        return [(len(ts) == len(tt), f"table_speed = {[round(v / RPM, 9) for v in ts]!r}: needs as many values as "
                 f"table_time ({len(tt)})", ("table_speed", "table_time")),
                (all(b > a for a, b in zip(tt, tt[1:])), f"table_time = {list(tt)!r}: must increase strictly [s]",
                 ("table_time",))]

    def code(self) -> int:
        """The law's number in the kernel."""
        return SPEED_PROFILES.index(self.kind)


@dataclass(frozen=True)
class RunOptions:
    """duration [s] simulated; every ``decimate``-th step recorded; a run whose disk-centre radius
    exceeds ``divergence_limit`` [m] ('auto': a third of the rotor's outer radius R, the blade tips' or
    without blades the disk's, 0.5 m on the paper's rotor; ``divergence_radius``), or whose state is not
    finite, stops as diverged; with ``bearing_failure`` a bearing whose load exceeds its capacity fails and
    is removed; ``chunks`` kernel calls (the granularity of progress reports and of the partial result of a
    stopped run)."""

    duration: float = param(1.2, Number("s", gt=0, le=600))
    decimate: int = param(10, Number("-", ge=1, integer=True))
    divergence_limit: float | str = param("auto", Either((Choice(("auto",)), Number("m", gt=0))))
    bearing_failure: bool = param(True, Flag())
    chunks: int = param(50, Number("-", ge=1, integer=True), config=False)

    def __post_init__(self) -> None:
        check(self)
        Number("-", ge=1, integer=True).check("chunks", self.chunks)

    def divergence_radius(self, tip_radius: float) -> float:
        """The divergence limit [m] for a rotor of outer radius R [m]: the given one, or R / 3 ('auto': the disk
        centre a third of R off the axis is no rotor any more)."""
        return tip_radius / 3.0 if self.divergence_limit == "auto" else float(self.divergence_limit)


@dataclass(frozen=True)
class BladeLoss:
    """The blade loss as a config gives it: at ``loss_time`` [s] the blade nearest ``loss_angle``
    [rad; config deg, fixed frame, at the loss instant; Fig. 12: 180 = 9 o'clock] goes, as the
    unbalance m_r of ``rotor.unbalance`` there or, with ``remove_blade``, by removing that blade's mass
    and stiffness (its unbalance then appears by itself); before and after it a residual unbalance
    ``residual_unbalance`` [kg m] at the rotor's unbalance phase acts (the steady state of Eq. 47 at
    the start). Without ``blade_loss`` no blade goes: the rotor's own unbalance m_r acts from the start
    at its phase (a plain unbalance run-down; ``residual_unbalance`` and the loss keys unused)."""

    loss_time: float = param(0.0, Number("s", ge=0))
    loss_angle: float = param(math.pi, Number("deg"), scale=DEG)
    remove_blade: bool = param(False, Flag())
    residual_unbalance: float = param(0.1, Number("kg m", ge=0))
    blade_loss: bool = param(True, Flag())

    def __post_init__(self) -> None:
        check(self)

    def initial_unbalance(self, rotor: Rotor) -> float:
        """The unbalance [kg m] of the steady state at the start: the residual before a blade loss, the rotor's
        own without one."""
        return self.residual_unbalance if self.blade_loss else rotor.unbalance.moment


@dataclass(frozen=True)
class Unbalances:
    """The rotating unbalances the kernel applies at the disk, ``axial_offset`` [m] from its centre:
    the residual ``residual_moment`` [kg m] at ``residual_angle`` [rad] from the rotor angle, always;
    from ``loss_time`` [s] the lost blade's ``loss_moment`` [kg m] at ``loss_angle`` [rad] from the
    rotor angle (fixed-frame angle theta(t) + loss_angle); with ``removed_blade`` >= 0 (0-based) that
    blade is removed at ``loss_time`` instead."""

    loss_time: float = 0.0
    loss_moment: float = 0.0
    loss_angle: float = 0.0
    removed_blade: int = -1
    residual_moment: float = 0.0
    residual_angle: float = 0.0
    axial_offset: float = 0.0


def lost_blade(loss: BladeLoss, count: int) -> int:
    """The blade nearest the loss angle at the loss, with the rotor angle 0 at t = 0 and blade j at
    2 pi (j + 1) / N (``blade_kinematics.blade_angle``).

    Args:
        loss: the blade loss (its fixed-frame angle [rad]).
        count: the number of blades N.

    Returns:
        The blade's index j (0-based)."""
    return (int(round(loss.loss_angle / (2 * math.pi) * count)) - 1) % count


def unbalances_of(loss: BladeLoss, rotor: Rotor) -> Unbalances:
    """The kernel's unbalances of a blade loss on ``rotor``: the lost blade's m_r (``rotor.unbalance``)
    or its removal, at the rotor-frame angle that puts it at ``loss.loss_angle`` at the loss for a rotor
    turning at the operating speed ``rotor.speed``, and the residual unbalance at the rotor's unbalance
    phase, both at the unbalance's axial offset."""
    ub = rotor.unbalance
    if not loss.blade_loss:  # the rotor's own unbalance from the start, no loss
        return Unbalances(residual_moment=ub.moment, residual_angle=ub.phase, axial_offset=ub.axial_offset)
    remove = loss.remove_blade
    return Unbalances(loss_time=loss.loss_time, loss_moment=0.0 if remove else ub.moment,
                      loss_angle=loss.loss_angle - rotor.speed * loss.loss_time,
                      removed_blade=lost_blade(loss, rotor.blades.count) if remove else -1,
                      residual_moment=loss.residual_unbalance, residual_angle=ub.phase, axial_offset=ub.axial_offset)
