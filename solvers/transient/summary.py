"""What a run found: its peaks, first contact and the inputs of Figs. 13-15 (Section 8.1), from the
recorded samples of a ``TransientResult``."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..blades import BladeForms, critical_tip_loads
from ..params import Rotor
from .inputs import RubCase
from .run import TransientResult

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
    Fig. 9), the peak total contact load [N]; the largest tip load [N]; the first contact's time and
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

    @property
    def beyond_linear_blade(self) -> bool:
        """The tips deflected beyond the range of the modal blade (``LINEAR_BLADE_LIMIT`` L)."""
        return self.max_tip_deflection_ratio > LINEAR_BLADE_LIMIT


def first_peak(radial: np.ndarray) -> int:
    """Index of the first clear maximum of the disk-centre radius after the loss (the 'free movement'
    right after the blade loss, Fig. 9's first peak): the first local maximum whose prominence is at
    least a tenth of the largest radius; the global maximum if there is none."""
    from scipy.signal import find_peaks

    if radial.size < 3:
        return int(np.argmax(radial))
    peaks, _ = find_peaks(radial, prominence=0.1 * float(radial.max()))
    return int(peaks[0]) if peaks.size else int(np.argmax(radial))


def first_contact(res: TransientResult, load: np.ndarray) -> tuple[float, float]:
    """(time [s] of the first contact event, its duration [s] until the total load ``load`` first falls
    to zero after it, or until the end); NaN for a run without contact."""
    starts = [e["time"] for e in res.events if e["kind"] == "contact_start"]
    if not starts:
        return float("nan"), float("nan")
    first = min(starts)
    after = (res.time >= first) & (load <= 0.0)
    return float(first), float(res.time[after][0] - first) if after.any() else float(res.time[-1] - first)


def summarise(res: TransientResult, case: RubCase, rotor: Rotor, forms: BladeForms) -> RunSummary:
    """The findings of the run ``res`` of ``rotor`` (its blades' ``forms``) against ``case``.

    Args:
        res: the recorded run.
        case: its rub case (clearance, lining).
        rotor: the rotor (operating speed [rad/s], unbalance, blades).
        forms: the blade forms of the run (for the rotating Euler load at the operating speed).

    Returns:
        The run's ``RunSummary``; peaks taken over the recorded samples."""
    radial = np.hypot(*res.disk_centre().T)
    load = res.tips.force.sum(axis=1)
    speed = res.speed()

    def peak(series: np.ndarray, at: int) -> Peak:
        return Peak(float(series[at]), float(res.time[at]), float(speed[at]))

    first, duration = first_contact(res, load)
    p_cr = critical_tip_loads(forms, rotor.speed)[0]
    tips = res.tips.force
    deflection = float(np.abs(res.tips.deflection).max())
    names = res.model.bearing_names
    displacement = res.bearing_displacement()
    return RunSummary(
        status=res.status, clearance=float(case.clearance), filler_stiffness=float(case.filler_stiffness),
        rub=str(case.name), time_end=float(res.time[-1]),
        disk_radial=peak(radial, int(np.argmax(radial))), first_disk_radial=peak(radial, first_peak(radial)),
        contact_load=peak(load, int(np.argmax(load)) if load.size else 0), max_tip_load=float(tips.max()),
        first_contact_time=first, first_contact_duration=duration,
        blades_beyond_critical_load=int((tips.max(axis=0) > p_cr).sum()), critical_tip_load_rotating=float(p_cr),
        max_tip_deflection=deflection, max_tip_deflection_ratio=float(deflection / rotor.blades.length),
        bearings_failed=int((~res.bearings_alive).sum()),
        unbalance_force=float(rotor.unbalance.moment * rotor.speed**2), tip_radius=float(rotor.blades.tip_radius),
        peak_bearing_load={n: float(res.bearing_load[:, j].max()) for j, n in enumerate(names)},
        peak_bearing_displacement={n: float(np.hypot(*displacement[:, j].T).max()) for j, n in enumerate(names)})
