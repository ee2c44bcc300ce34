"""What a run found: its peaks, first contact and the inputs of Figs. 13-15 (Section 8.1), over every
step of the run (the extremes the loop keeps, ``structures.Peaks``), not only its stored samples."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..blades import BladeForms, first_critical_tip_load
from ..params import Rotor
from .inputs import RubCase
from .run import TransientResult
from .structures import Peaks

#: lateral tip deflection / blade length beyond which the modal blade (linear, with second-order
#: shortening) is outside its range: its shortening 1/2 int eta'^2 is then off by more than a few per cent
LINEAR_BLADE_LIMIT = 0.2


@dataclass(frozen=True)
class Peak:
    """The largest value of a series [its unit] with its time [s] and the spin then [rad/s]."""

    value: float
    time: float
    speed: float


@dataclass(frozen=True)
class RunSummary:
    """One run's findings: the status; the case (clearance [m], K_rub [N/m], lining name); the last time
    [s]; the peak disk-centre movement [m] and its first clear peak (the free movement after the loss,
    Fig. 9), the peak total contact load [N] and its peak averaged over the blade's axial transit time
    2 L / c_b (``events.transit_average``: the load the blades pass on, which a case's stiffness and the
    axial resolution do not set) [N]; the largest tip load [N]; the first contact's time and
    duration [s]; the blades whose load passed the rotating Euler load [N] (pulse buckling); the
    largest tip deflection [m] and its ratio to L; the bearings failed; the unbalance force
    m_r Omega_0^2 [N] and the tip radius R [m] (the normalisations of Figs. 13-15); each bearing's
    peak load [N] and peak displacement [m] by name."""

    status: str
    clearance: float
    filler_stiffness: float
    rub: str
    time_end: float
    disk_radial: Peak
    first_disk_radial: Peak
    contact_load: Peak
    transit_contact_load: Peak
    max_tip_load: float
    first_contact_time: float
    first_contact_duration: float
    blades_beyond_critical_load: int
    critical_tip_load_rotating: float
    max_tip_deflection: float
    max_tip_deflection_ratio: float
    bearings_failed: int
    unbalance_force: float
    tip_radius: float
    peak_bearing_load: dict[str, float]
    peak_bearing_displacement: dict[str, float]
    blade_model: str = "modal"

    @property
    def beyond_linear_blade(self) -> bool:
        """The modal blade's tips deflected beyond its range (``LINEAR_BLADE_LIMIT`` L; the exact blade
        has no such limit)."""
        return self.blade_model == "modal" and self.max_tip_deflection_ratio > LINEAR_BLADE_LIMIT


def local_maxima(x: np.ndarray) -> np.ndarray:
    """Indices of the local maxima of ``x`` (a sample higher than its neighbours; a flat top, one in its
    middle, rounded down), ascending: the candidates of ``scipy.signal.find_peaks``."""
    rise = np.flatnonzero(np.diff(x) != 0.0)  # the samples where x changes: a plateau counts once
    if rise.size < 2:
        return np.zeros(0, dtype=int)
    step = np.sign(np.diff(x)[rise])
    top = np.flatnonzero((step[:-1] > 0) & (step[1:] < 0))  # up into a sample (run), down after it
    first, last = rise[top] + 1, rise[top + 1]
    return (first + last) // 2


def prominence(x: np.ndarray, i: int) -> float:
    """The prominence of the peak x[i]: its height above the higher of the lowest points on either side
    between it and the nearest higher sample (or the end): the definition of ``scipy.signal.find_peaks``."""
    higher_left = np.flatnonzero(x[:i] > x[i])
    higher_right = np.flatnonzero(x[i + 1:] > x[i])
    left = x[(higher_left[-1] + 1 if higher_left.size else 0):i + 1].min()
    right = x[i:(i + 1 + higher_right[0] if higher_right.size else x.size)].min()
    return float(x[i] - max(left, right))


def first_prominent(x: np.ndarray, least: float) -> int | None:
    """The first local maximum of ``x`` whose prominence is at least ``least``, None if there is none."""
    return next((int(i) for i in local_maxima(x) if prominence(x, int(i)) >= least), None)


def first_peak(peaks: Peaks) -> Peak:
    """The first clear maximum of the disk-centre radius after the loss (the 'free movement' right after
    the blade loss, Fig. 9's first peak): the first local maximum whose prominence is at least a tenth
    of the largest radius, over every step (found among the radius' turning points, which give every
    prominence exactly); the largest radius if there is none."""
    k = int(peaks.turn_count[0])
    radius = peaks.turn_radius[:k]
    largest = Peak(float(peaks.disk_radius[0]), float(peaks.disk_time[0]), float(peaks.disk_speed[0]))
    i = first_prominent(radius, 0.1 * largest.value) if k >= 3 else None
    if i is None:
        return largest
    return Peak(float(radius[i]), float(peaks.turn_time[i]), float(peaks.turn_speed[i]))


def first_contact(peaks: Peaks, time_end: float) -> tuple[float, float]:
    """(time [s] of the first step with a tip in contact, the first contact's duration [s] until the total
    contact load first falls to zero after it, or until the end ``time_end``); NaN without contact."""
    first, end = float(peaks.first_contact[0]), float(peaks.first_contact_end[0])
    if np.isnan(first):
        return first, float("nan")
    return first, (end if not np.isnan(end) else time_end) - first


def summarise(res: TransientResult, case: RubCase, rotor: Rotor, forms: BladeForms) -> RunSummary:
    """The findings of the run ``res`` of ``rotor`` (its blades' ``forms``) against ``case``, every peak
    over every step of the run (not only the stored samples).

    Args:
        res: the run.
        case: its rub case (clearance, lining).
        rotor: the rotor (operating speed [rad/s], unbalance, blades).
        forms: the blade forms of the run (for the rotating Euler load at the operating speed).

    Returns:
        The run's ``RunSummary``."""
    p = res.peaks
    first, duration = first_contact(p, float(res.time[-1]))
    p_cr = first_critical_tip_load(forms, rotor.speed)
    deflection = float(p.tip_deflection.max(initial=0.0))
    length = rotor.blades.length if rotor.has_blades else float("nan")
    names = res.model.bearing_names
    return RunSummary(
        status=res.status, clearance=float(case.clearance) if case.casing else float("nan"),
        filler_stiffness=float(case.filler_stiffness),
        rub=str(case.name), time_end=float(res.time[-1]),
        disk_radial=Peak(float(p.disk_radius[0]), float(p.disk_time[0]), float(p.disk_speed[0])),
        first_disk_radial=first_peak(p),
        contact_load=Peak(float(p.contact_load[0]), float(p.contact_time[0]), float(p.contact_speed[0])),
        transit_contact_load=Peak(max(float(p.transit_load[0]), 0.0), float(p.transit_time[0]),
                                  float(p.transit_speed[0])),
        max_tip_load=float(p.tip_load.max(initial=0.0)), first_contact_time=first, first_contact_duration=duration,
        blades_beyond_critical_load=int((p.tip_load > p_cr).sum()), critical_tip_load_rotating=float(p_cr),
        max_tip_deflection=deflection, max_tip_deflection_ratio=float(deflection / length),
        bearings_failed=int((~res.bearings_alive).sum()),
        unbalance_force=float(rotor.unbalance.moment * rotor.speed**2), tip_radius=float(rotor.outer_radius),
        peak_bearing_load={n: float(p.bearing_load[j]) for j, n in enumerate(names)},
        peak_bearing_displacement={n: float(p.bearing_displacement[j]) for j, n in enumerate(names)},
        blade_model=res.model.blade_model)
