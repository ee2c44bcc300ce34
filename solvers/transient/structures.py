"""The compiled kernel's inputs and state as named structures (named tuples, which numba compiles):
no positional tuples, no parameter indices. ``build`` fills the model parts from the bladed rotor and
the run's inputs; ``run`` makes the state and the recorder."""

from __future__ import annotations

from collections import namedtuple
from dataclasses import fields
from typing import NamedTuple

import numpy as np

from .exact import RodArrays
from .inputs import RubCase


class ShaftArrays(NamedTuple):
    """The shaft and disk over the n_s shaft coordinates f (fixed frame), bearings apart:

    centre S_c, slope S_phi (2, n_s): disk centre (u, v)(l) [m] and slopes (u', v')(l) [rad] of f;
    centre_gram S_c^T S_c; mass M [kg] (shaft, disk M_D, J_D); damping C [N s/m] (shaft internal
    damping); gyroscopic G [kg m^2] per rad/s; stiffness K [N/m] (bending, steady axial load);
    circulatory K_I [N s/m] per rad/s (internal damping); torque_operator K_T per N m; torque T_0 [N m]."""

    centre: np.ndarray
    slope: np.ndarray
    centre_gram: np.ndarray
    mass: np.ndarray
    damping: np.ndarray
    gyroscopic: np.ndarray
    stiffness: np.ndarray
    circulatory: np.ndarray
    torque_operator: np.ndarray
    torque: float


class BearingArrays(NamedTuple):
    """Bearing stations: station (b, 2, n_s) giving the shaft's (u, v) [m] there; stiffness (b, 2, 2)
    [N/m], damping (b, 2, 2) [N s/m]; capacity (b,) [N], the load at which a bearing fails."""

    station: np.ndarray
    stiffness: np.ndarray
    damping: np.ndarray
    capacity: np.ndarray


class BladeArrays(NamedTuple):
    """N identical blades of n modes (``blades.BladeForms``): count N; modes n; cos_stagger, sin_stagger;
    total_mass int rhoA [kg], radius_first int rhoA (r+s) [kg m], radius_second int rhoA (r+s)^2
    [kg m^2]; spin_softening (the -Omega^2 cos^2(beta) M term); tip_radius R [m]; mass M_b, its inverse,
    first_moment y1 = int rhoA Y [kg], radius_moment yr = int rhoA (r+s) Y [kg m], bending K_b [N/m],
    centrifugal K_cf [kg] per (rad/s)^2, geometric G [1/m] per N of tip force, damping C_b [N s/m],
    tip Y(L) [-]; schur (2, 2): [y1; yr] M_b^-1 [y1, yr] (the blades' part of the shaft's effective mass);
    solved_first M_b^-1 y1 [1] and solved_radius M_b^-1 yr [m] (a blade's response to the disk's
    accelerations and to the spin rate); pitch_cos, pitch_sin (N,): cos, sin of blade j's place
    2 pi (j + 1) / N on the disk (``blade_kinematics.blade_angle``)."""

    count: int
    modes: int
    cos_stagger: float
    sin_stagger: float
    total_mass: float
    radius_first: float
    radius_second: float
    spin_softening: bool
    tip_radius: float
    mass: np.ndarray
    mass_inv: np.ndarray
    first_moment: np.ndarray
    radius_moment: np.ndarray
    bending: np.ndarray
    centrifugal: np.ndarray
    geometric: np.ndarray
    damping: np.ndarray
    tip: np.ndarray
    schur: np.ndarray
    solved_first: np.ndarray
    solved_radius: np.ndarray
    pitch_cos: np.ndarray
    pitch_sin: np.ndarray


#: the rub case as the kernel reads it: every number of ``RubCase`` under its own name (a field added to the
#: rub case reaches the kernel as it is), the blade chord c [m] of the cutting and ploughing laws,
#: complete_tip (``RubCase.tip_position`` == 'complete'), the stiffness the kernel applies at a tip,
#: tip_stiffness [N/m^e], the one the disk meets through a blade, disk_stiffness [N/m^e] (the case in
#: series with the blade's axial stiffness; ``build.contact_law``), the blade's rotating Euler load at
#: the operating speed, euler_load [N] (the euler_load events), and the blade's axial transit time
#: 2 L / c_b = 2 L sqrt(rho_b / E_b), transit_time [s] (the window of the transit-averaged contact load)
ContactLaw = namedtuple("ContactLaw", [f.name for f in fields(RubCase) if not isinstance(f.default, str)]
                        + ["chord", "complete_tip", "tip_stiffness", "disk_stiffness", "euler_load", "transit_time"])


class SpeedLaw(NamedTuple):
    """``SpeedProfile`` in the kernel's terms: kind (index in SPEED_PROFILES); deceleration [rad/s^2];
    time_constant [s]; polar_inertia J [kg m^2] of the whole rotor; gas_coefficient [N m s^2] (gas
    torque = coefficient Omega |Omega|); drive_torque [N m]; min_speed [rad/s]; spin_reaction; the
    table (time [s], speed [rad/s])."""

    kind: int
    deceleration: float
    time_constant: float
    polar_inertia: float
    gas_coefficient: float
    drive_torque: float
    min_speed: float
    spin_reaction: bool
    table_time: np.ndarray
    table_speed: np.ndarray


class UnbalanceTerms(NamedTuple):
    """``Unbalances`` for the kernel (moments [kg m], angles [rad] from the rotor angle, time [s],
    axial offset [m], the removed blade's index or -1)."""

    loss_time: float
    loss_moment: float
    loss_angle: float
    removed_blade: int
    residual_moment: float
    residual_angle: float
    axial_offset: float


class Scratch(NamedTuple):
    """Work arrays of one right-hand-side evaluation. Per blade (N,): blade_angle theta_j [rad] and its
    cos_angle, sin_angle; the tip's reach [m], reach_rate and slide (sliding velocity) [m/s]; the reach's
    gradient (``blade_kinematics.TipGradient``: grad_ct, grad_sr, grad_eta, grad_theta), the tip's
    tangential offset c_t + cos(b) eta [m] and the disk slopes s_t, s_r [rad] along the blade; the tip's
    loads on the disk centre along e_r, e_t [N], on the slopes along e_r, e_t [N m] and on the blade's
    Y(L) [N] (``contacts.tip_loads``); slope_t p_t = e_t . phi [rad] and slope_rate_t [rad/s] (the
    blade coupling's). frame_sums (3, 2, 2): sums of e_r e_r^T, e_t e_t^T,
    e_t e_r^T over the present blades. shaft_rhs (n_s), effective_mass and its factor (n_s, n_s),
    factor_key (13): the present blades' mass and frame sums the inverse was made for (NaN: none yet);
    disk_block D (4, 4) [kg, kg m, kg m^2] of F = M_0 + P^T D P (``lateral.disk_block``) and the base of the
    low-rank updates (``lateral.refresh_inverse``): base_disk D_0 (NaN: none yet), base_inverse F_0^-1,
    base_response W = F_0^-1 P^T (n_s, 4), base_capacity Q = P W (4, 4); capacity I + (D - D_0) Q and its
    inverse (4, 4), update_rows (D - D_0) W^T (4, n_s);
    blade_stiffness (n, n) at the current speed (transposed). Blade columns (n, N), the blade index innermost
    so that the loops over the blades vectorise: blade_coords X[a, j] and blade_rates X'[a, j] of the state
    (``contacts.blade_columns``), geometric_x G X_j [m], blade_rhs rb_j, blade_solve M_b^-1 rb_j; per blade
    their products: tip_rate eta_j'(L) [m/s], quadratic X_j^T G X_j [m^2] and quadratic_rate (G X_j) . X_j'
    [m^2/s], first_x y1 . X_j and radius_x yr . X_j [kg m], first_rate y1 . X_j' [kg m/s], first_solve
    y1 . M_b^-1 rb_j and radius_solve yr . M_b^-1 rb_j, spin_coupling (rb_j's spin term per unit yr) [N / (kg m)];
    spare_rate (2 n_total + 2) for the spin-reaction solve."""

    blade_angle: np.ndarray
    cos_angle: np.ndarray
    sin_angle: np.ndarray
    reach: np.ndarray
    reach_rate: np.ndarray
    slide: np.ndarray
    grad_ct: np.ndarray
    grad_sr: np.ndarray
    grad_eta: np.ndarray
    grad_theta: np.ndarray
    centre_t: np.ndarray
    slope_s_t: np.ndarray
    slope_s_r: np.ndarray
    load_cr: np.ndarray
    load_ct: np.ndarray
    load_sr: np.ndarray
    load_st: np.ndarray
    load_eta: np.ndarray
    slope_t: np.ndarray
    slope_rate_t: np.ndarray
    tip_rate: np.ndarray
    quadratic: np.ndarray
    quadratic_rate: np.ndarray
    first_x: np.ndarray
    radius_x: np.ndarray
    first_rate: np.ndarray
    first_solve: np.ndarray
    radius_solve: np.ndarray
    spin_coupling: np.ndarray
    frame_sums: np.ndarray
    shaft_rhs: np.ndarray
    effective_mass: np.ndarray
    factor: np.ndarray
    inverse: np.ndarray
    load_response: np.ndarray
    factor_key: np.ndarray
    disk_block: np.ndarray
    base_disk: np.ndarray
    base_inverse: np.ndarray
    base_response: np.ndarray
    base_capacity: np.ndarray
    capacity: np.ndarray
    capacity_inverse: np.ndarray
    update_rows: np.ndarray
    blade_stiffness: np.ndarray
    blade_coords: np.ndarray
    blade_rates: np.ndarray
    blade_rhs: np.ndarray
    blade_solve: np.ndarray
    geometric_x: np.ndarray
    spare_rate: np.ndarray


class Kernel(NamedTuple):
    """Everything the compiled right-hand side reads; ``rods`` the exact blades (``rods.active``) or a
    placeholder (the modal blades of ``blades``)."""

    shaft: ShaftArrays
    bearings: BearingArrays
    blades: BladeArrays
    contact: ContactLaw
    speed: SpeedLaw
    unbalance: UnbalanceTerms
    scratch: Scratch
    rods: RodArrays


class TipDiagnostics(NamedTuple):
    """Per blade at one instant (arrays (N,), or (rows, N) when recorded): force F_j [N] on the tip
    (case and lining), filler its lining part [N], cutting (1 while the tip cuts the lining), deflection
    eta_j(L) [m], friction_torque and plough_torque [N m]."""

    force: np.ndarray
    filler: np.ndarray
    cutting: np.ndarray
    deflection: np.ndarray
    friction_torque: np.ndarray
    plough_torque: np.ndarray


class RunState(NamedTuple):
    """What changes along a run besides the state vector: present blades, alive bearings, the lining's
    wear [m] per cell, the tips' diagnostics of the last evaluation, each tip's contact state (0/1), the
    cell each tip is cutting (-1: none) with its deepest incursion there [m], and whether a tip's load
    passed the Euler load in its current contact (0/1)."""

    present: np.ndarray
    alive: np.ndarray
    wear: np.ndarray
    tips: TipDiagnostics
    in_contact: np.ndarray
    cut_cell: np.ndarray
    cut_depth: np.ndarray
    beyond_euler: np.ndarray


class Peaks(NamedTuple):
    """A run's extremes over every step (arrays updated in place by the loop; ``decimate`` only thins
    the stored samples): the largest disk-centre radius [m] with its time [s] and spin [rad/s]; the
    largest total contact load [N] with its time and spin; per blade the largest tip load [N] and the
    largest |eta(L)| [m]; per bearing the largest load [N] and displacement [m]; the first contact's
    time and the time its total load first fell to zero after it [s] (NaN until then); the turning
    points of the radius (radius, time, spin; ``turn_count`` of them, with the first and the last
    sample), from which the first clear peak is found exactly, and the running state of their search
    (``turn_direction``: 0 unknown, +1 rising, -1 falling; the candidate extreme); the largest total
    contact load averaged over the blade's axial transit time (``events.transit_average``) with its time
    and spin, and its running state: the last loads and their times (rings, newest at ``window_head``)
    and the window's length ``window_span`` = the transit time [s]."""

    disk_radius: np.ndarray
    disk_time: np.ndarray
    disk_speed: np.ndarray
    contact_load: np.ndarray
    contact_time: np.ndarray
    contact_speed: np.ndarray
    tip_load: np.ndarray
    tip_deflection: np.ndarray
    bearing_load: np.ndarray
    bearing_displacement: np.ndarray
    first_contact: np.ndarray
    first_contact_end: np.ndarray
    turn_radius: np.ndarray
    turn_time: np.ndarray
    turn_speed: np.ndarray
    turn_count: np.ndarray
    turn_direction: np.ndarray
    turn_candidate: np.ndarray
    transit_load: np.ndarray
    transit_time: np.ndarray
    transit_speed: np.ndarray
    load_window: np.ndarray
    time_window: np.ndarray
    window_head: np.ndarray
    window_span: np.ndarray


def new_peaks(count: int, bearings: int, capacity: int, window_span: float = 0.0, ring: int = 2) -> Peaks:
    """Empty extremes for ``count`` blades, ``bearings`` bearings and ``capacity`` turning points, the
    transit average over ``window_span`` [s] from a ring of the last ``ring`` loads (more than the
    steps in a window)."""
    def one(value: float = -np.inf) -> np.ndarray:
        return np.full(1, value)

    return Peaks(disk_radius=one(), disk_time=one(0.0), disk_speed=one(0.0), contact_load=one(), contact_time=one(0.0),
                 contact_speed=one(0.0), tip_load=np.zeros(count), tip_deflection=np.zeros(count),
                 bearing_load=np.zeros(bearings), bearing_displacement=np.zeros(bearings),
                 first_contact=one(np.nan), first_contact_end=one(np.nan), turn_radius=np.zeros(capacity),
                 turn_time=np.zeros(capacity), turn_speed=np.zeros(capacity), turn_count=np.zeros(1, dtype=np.int64),
                 turn_direction=np.zeros(1, dtype=np.int64), turn_candidate=np.zeros(3), transit_load=one(),
                 transit_time=one(0.0), transit_speed=one(0.0), load_window=np.zeros(max(ring, 2)),
                 time_window=np.full(max(ring, 2), -np.inf), window_head=np.zeros(1, dtype=np.int64),
                 window_span=one(float(window_span)))


class Recorder(NamedTuple):
    """What a run keeps: samples every ``decimate`` steps and at the last step (time (rows,) [s], state
    (rows, 2 n + 2), tips (each (rows, N)), bearing_load (rows, b) [N]); events (capacity, 4): time,
    kind (EVENT_KINDS), index, value; and the extremes over every step (``Peaks``)."""

    time: np.ndarray
    state: np.ndarray
    tips: TipDiagnostics
    bearing_load: np.ndarray
    events: np.ndarray
    peaks: Peaks


class Guards(NamedTuple):
    """The loop's settings: the fixed ``step`` [s]; record every ``decimate`` steps and the last of the
    run's ``steps``; stop as diverged beyond ``divergence_limit`` [m]; let bearings fail
    (``bearing_failure``)."""

    step: float
    steps: int
    decimate: int
    divergence_limit: float
    bearing_failure: bool


class Counters(NamedTuple):
    """Where a chunk of the loop ended: time [s], steps done, rows recorded, events recorded, status
    (``events.stop_code``: 0 running or done, 1 diverged, 2 numerically unstable)."""

    time: float
    steps: int
    rows: int
    events: int
    status: int


def tip_diagnostics(count: int, rows: int | None = None) -> TipDiagnostics:
    """Zeroed diagnostics for ``count`` blades (and ``rows`` samples)."""
    shape = (count,) if rows is None else (rows, count)
    return TipDiagnostics(*(np.zeros(shape) for _ in TipDiagnostics._fields))
