"""Modal-check stage: Tables 2-4, Fig. 7 (the spinning tip-disk cantilever), system modes, the bladed
rotor's Campbell diagram and critical speeds, unbalance response (Fig. 6) and mode shapes (Fig. 5),
written as Parquet tables and one ``modal.rrd``."""

from __future__ import annotations

import functools
import logging
from collections.abc import Callable

import numpy as np
import pandas as pd

from solvers import modal
from solvers.fit import fit_bearing_stiffness
from solvers.params import Rotor
from solvers.stability import NEUTRAL_LOG_DECREMENT
from solvers.system import LinearModel

from ..build import RPM, Discretisation, discretisation_from, grid_rpm, linear_model, modal_settings_from, rotor_from
from ..context import Job
from ..progress import Progress
from ..settings import ModalSettings
from ..shared import shared_parts
from ..views.modal import record
from .paper_tables import convergence, fig7, table2, table3, table4

log = logging.getLogger(__name__)


def mode_kind(share: float, whirl: float, nd: int, threshold: float) -> str:
    """'shaft bending' (shaft-dominated), else 'blade <k>ND'."""
    if share >= threshold:
        return "shaft bending"
    return f"blade {nd}ND" if nd >= 0 else "blade"


def listing_order(ms: modal.ModeSet, nd: np.ndarray, fmax: float) -> np.ndarray:
    """The modes below ``fmax`` [Hz] ascending in frequency, a cluster of equal frequencies (the identical
    blades' modes of several nodal diameters, a doublet at rest) by nodal diameter, then forward before
    backward: an order that does not depend on the eigen-solver's round-off."""
    f = ms.frequency
    below = np.flatnonzero(f <= fmax)
    below = below[np.argsort(f[below], kind="stable")]
    cluster = modal.cluster_labels(f[below])
    return below[np.lexsort((-ms.whirl[below], nd[below], cluster))]


def mode_rows(model: LinearModel, speed: float, threshold: float, fmax: float,
              ms: modal.ModeSet | None = None) -> list[dict]:
    """One row per mode below ``fmax`` [Hz] at ``speed`` [rad/s], named and classified."""
    ms = ms if ms is not None else modal.modes(model, speed, min_shaft_share=threshold)
    nd = modal.nodal_diameter(model, ms.shapes)
    rows = []
    for i in listing_order(ms, nd, fmax):
        shaft = ms.shaft_share[i] >= threshold
        rows.append({"speed_rpm": float(grid_rpm(speed)), "mode": len(rows) + 1, "frequency_hz": ms.frequency[i],
                     "whirl": ms.whirl[i],
                     "family": ("forward" if ms.whirl[i] >= 0 else "backward") if shaft else "blade",
                     "shaft_share": ms.shaft_share[i], "nodal_diameter": int(nd[i]),
                     "kind": mode_kind(ms.shaft_share[i], ms.whirl[i], int(nd[i]), threshold),
                     "log_decrement": ms.log_decrement[i], "damping_ratio": ms.damping_ratio[i]})
    return rows


MODE_UNITS = {"speed_rpm": "rpm", "mode": "-", "frequency_hz": "Hz", "whirl": "-", "family": "-",
              "shaft_share": "-", "nodal_diameter": "-", "kind": "-", "log_decrement": "-", "damping_ratio": "-"}


def system_modes(job: Job, settings: ModalSettings, model: LinearModel, disc: Discretisation,
                 operating: float) -> pd.DataFrame:
    """The modes of the rotor model at rest and at the ``operating`` speed [rad/s], named."""
    rows = []
    for speed in (0.0, operating):
        rows += mode_rows(model, speed, settings.min_shaft_share, settings.campbell_max_hz)
    df = pd.DataFrame(rows)
    job.table("system_modes", df, units=MODE_UNITS,
              description="Complex modes of the rotor model (model.blades, model.blade_angles) at rest and at "
                          "the operating speed, below modal.campbell_max_hz; shaft_share = shaft part of the "
                          "modal kinetic energy; whirl = forward minus backward share of the shaft kinetic "
                          "energy (+1 forward circular, -1 backward); nodal_diameter of the blade motion.",
              extra={"blades": disc.blades, "blade_angles": disc.blade_angles})
    return df


def unstable_branches(camp: pd.DataFrame) -> list[str]:
    """'<family> <mode> from <rpm> rpm' for each Campbell branch with a negative log decrement (below
    -NEUTRAL_LOG_DECREMENT: an undamped mode's rounding noise is not an instability)."""
    out = []
    for (fam, mode), g in camp.groupby(["family", "mode"], sort=False):
        bad = g[g.log_decrement < -NEUTRAL_LOG_DECREMENT]
        if len(bad):
            out.append(f"{fam} {mode} from {bad.speed_rpm.min():.0f} rpm (least delta {bad.log_decrement.min():.3g})")
    return out


def campbell(job: Job, settings: ModalSettings, model: LinearModel, disc: Discretisation,
             speed: float) -> pd.DataFrame:
    """The Campbell diagram (branches of the shaft-dominated modes, every mode below campbell_max_hz) and
    the critical speeds from its grid (``speed`` the operating speed [rad/s])."""
    top = settings.campbell_max_rpm * RPM
    speeds = np.linspace(0.0, top, settings.campbell_points)
    share = settings.min_shaft_share
    sets = modal.mode_sets(model, speeds, share)
    c = modal.campbell(model, speeds, settings.campbell_modes, share, sets=sets)
    df = pd.DataFrame({"speed_rpm": grid_rpm(c["speed"]), "family": c["family"], "mode": c["mode"],
                       "frequency_hz": c["frequency"], "log_decrement": c["log_decrement"], "whirl": c["whirl"]})
    unstable = unstable_branches(df)
    if unstable:
        hint = (" The frozen blade angles (model.blade_angles=frozen, the paper's model) give a spurious negative "
                "stiffness at speed; model.blade_angles=coleman is exact (docs/paper-notes.md, 'Blade angles')."
                if disc.blade_angles == "frozen" else "")
        log.warning("modal: Campbell branches with negative log decrement: %s.%s", "; ".join(unstable), hint)
    job.table("campbell", df, units={"speed_rpm": "rpm", "family": "-", "mode": "-", "frequency_hz": "Hz",
                                     "log_decrement": "-", "whirl": "-"},
              description="Campbell diagram of the bladed rotor: whirl frequencies of the first shaft-dominated "
                          "forward and backward modes (shaft share >= modal.min_shaft_share), each followed as "
                          "a branch by continuity of its signed whirl frequency and shaft mode shape; family and "
                          "mode name the branch (by its whirl once decided, numbered by frequency at rest), whirl "
                          "(+1 forward, -1 backward) says how it whirls at each speed (a backward branch that "
                          "passes through zero frequency turns forward).",
              extra={"blade_angles": disc.blade_angles, "unstable_branches": unstable})
    allrows = []
    for w, ms in zip(speeds, sets):
        allrows += mode_rows(model, w, share, settings.campbell_max_hz, ms)
    job.table("campbell_all", pd.DataFrame(allrows), units=MODE_UNITS,
              description="Every mode below modal.campbell_max_hz at each Campbell speed, named (shaft bending / "
                          "blade kND), for the full Campbell diagram of the bladed rotor.")
    critical_speeds(job, settings, model, speeds, sets, speed)
    return df


#: the 'auto' critical-speed search goes at most this many times the higher of the Campbell diagram's top and the
#: operating speed
CRITICAL_SEARCH_CAP = 4.0
#: the search grid's spacing beyond the Campbell diagram, in the Campbell grid's (a crossing is bracketed on it and
#: located by Brent's method, the branch followed inside the bracket: the grid need not be fine)
SEARCH_SPACING = 4.0


def all_crossed(model: LinearModel, speeds: np.ndarray, sets: list[modal.ModeSet], count: int) -> bool:
    """Whether the first ``count`` forward and backward branches all cross 1X on the grid."""
    found = [c for fam in ("forward", "backward") for c in modal.crossing_brackets(model, speeds, sets, fam, count)]
    return len(found) == 2 * count and all(c.brackets.size for c in found)


def critical_search_grid(settings: ModalSettings, model: LinearModel, speed: float, speeds: np.ndarray,
                         sets: list[modal.ModeSet]) -> tuple[np.ndarray, list[modal.ModeSet], float]:
    """The speed grid [rad/s], its ModeSets and the top [rad/s] of the critical-speed search: the Campbell grid
    ``speeds`` extended at SEARCH_SPACING times its spacing to ``modal.critical_max_rpm``, or ('auto') doubling
    its range until the first ``campbell_modes`` forward and backward branches have all crossed 1X, at most
    CRITICAL_SEARCH_CAP times the higher of its top and the operating ``speed`` [rad/s]."""
    auto = settings.critical_max_rpm == "auto"
    top = CRITICAL_SEARCH_CAP * max(speeds[-1], speed) if auto else float(settings.critical_max_rpm) * RPM
    step = SEARCH_SPACING * (speeds[1] - speeds[0])
    while speeds[-1] < top * (1 - 1e-12) and not (auto and all_crossed(model, speeds, sets, settings.campbell_modes)):
        end = min(top, 2.0 * speeds[-1]) if auto else top
        more = np.linspace(speeds[-1], end, max(int(np.ceil((end - speeds[-1]) / step)), 1) + 1)[1:]
        speeds = np.concatenate([speeds, more])
        sets = sets + modal.mode_sets(model, more, settings.min_shaft_share)
    return speeds, sets, (speeds[-1] if auto else top)


def critical_speeds(job: Job, settings: ModalSettings, model: LinearModel, speeds: np.ndarray,
                    sets: list[modal.ModeSet], speed: float) -> pd.DataFrame:
    """The 1X crossings of the first ``campbell_modes`` forward and backward branches, root-found between the
    points of the Campbell grid ``speeds`` [rad/s], extended beyond it (``critical_search_grid``; ``speed`` the
    operating speed [rad/s])."""
    speeds, sets, top = critical_search_grid(settings, model, speed, speeds, sets)
    crit = []
    for fam in ("forward", "backward"):
        for mode, w in modal.critical_speeds(model, speeds, fam, settings.campbell_modes,
                                             min_shaft_share=settings.min_shaft_share, sets=sets):
            if w <= top:
                crit.append({"family": fam, "mode": mode, "speed_rpm": w / RPM, "frequency_hz": w / (2 * np.pi)})
    cdf = pd.DataFrame(crit, columns=["family", "mode", "speed_rpm", "frequency_hz"])
    missing = [f"{fam} {m}" for fam in ("forward", "backward") for m in range(1, settings.campbell_modes + 1)
               if not ((cdf.family == fam) & (cdf["mode"] == m)).any()]
    if missing:
        log.info("modal: no 1X crossing of %s below %.0f rpm (modal.critical_max_rpm)", ", ".join(missing), top / RPM)
    job.table("critical_speeds", cdf, units={"family": "-", "mode": "-", "speed_rpm": "rpm", "frequency_hz": "Hz"},
              description="Speeds where a whirl frequency of the first modal.campbell_modes forward and backward "
                          "branches crosses the 1X line, root-found (Brent) between grid points (the Campbell "
                          "grid's, then 4x its spacing beyond it), from rest to search_max_rpm "
                          "(modal.critical_max_rpm; auto: beyond the Campbell diagram until every branch has "
                          "crossed, or 4x the higher of its top and the operating speed); not_found lists the "
                          "branches that do not cross below it.",
              extra={"search_max_rpm": float(top / RPM), "not_found": missing})
    return cdf


def unbalance(job: Job, settings: ModalSettings, model: LinearModel, rotor: Rotor) -> pd.DataFrame:
    """The steady unbalance response (Fig. 6) at the bearing station and the disk."""
    speeds = np.linspace(0.0, settings.unbalance_max_rpm * RPM, settings.unbalance_points)[1:]
    station = next(b for b in rotor.bearings if b.name == settings.unbalance_station)
    ub = rotor.unbalance
    f = modal.unbalance_response(model, speeds, ub.moment, ub.phase, ub.axial_offset)
    uv = f @ model.station(station.position).T
    disk = f @ model.station(rotor.disk_position).T
    df = pd.DataFrame({
        "speed_rpm": grid_rpm(speeds), "station": station.name, "z": station.position,
        "u_amplitude": np.abs(uv[:, 0]), "u_phase_deg": np.degrees(np.angle(uv[:, 0])) - np.degrees(ub.phase),
        "v_amplitude": np.abs(uv[:, 1]), "v_phase_deg": np.degrees(np.angle(uv[:, 1])) - np.degrees(ub.phase),
        "disk_u_amplitude": np.abs(disk[:, 0]), "disk_v_amplitude": np.abs(disk[:, 1]),
        "unbalance_force": ub.moment * speeds**2,
    })
    job.table("unbalance_response", df, units={
        "speed_rpm": "rpm", "station": "-", "z": "m", "u_amplitude": "m", "u_phase_deg": "deg",
        "v_amplitude": "m", "v_phase_deg": "deg", "disk_u_amplitude": "m", "disk_v_amplitude": "m",
        "unbalance_force": "N"},
        description="Steady unbalance response (Eq. 47, Fig. 6): u = Re(A e^{i(Omega t + phase)}) at the "
                    "station for F = m_r Omega^2 at the disk; phase relative to the unbalance direction.")
    return df


def fit(job: Job, settings: ModalSettings, rotor: Rotor, disc: Discretisation) -> tuple[Rotor, pd.DataFrame]:
    """The free bearings' stiffness fitted to the target system modes; the rotor with them."""
    res = fit_bearing_stiffness(rotor, lambda r: linear_model(r, disc), list(settings.fit_free),
                                list(settings.fit_targets_hz), settings.min_shaft_share)
    before = {b.name: b.stiffness[0, 0] for b in rotor.bearings}
    rows = [{"bearing": b.name, "position": b.position, "stiffness_before": before[b.name],
             "stiffness_after": b.stiffness[0, 0], "free": b.name in settings.fit_free} for b in res.bearings]
    df = pd.DataFrame(rows)
    job.table("bearing_fit", df, units={"bearing": "-", "position": "m", "stiffness_before": "N/m",
                                        "stiffness_after": "N/m", "free": "-"},
              description="Least-squares fit (log10 k) of the free bearings' isotropic stiffness to the "
                          "target shaft-dominated system modes at rest, on the configured model.",
              extra={"targets_hz": list(res.targets_hz), "achieved_hz": list(res.achieved_hz),
                     "success": res.success, "message": res.message})
    log.info("bearing fit: %s -> %s Hz (targets %s)", {r["bearing"]: f"{r['stiffness_after']:.6g}" for r in rows},
             [round(float(f), 4) for f in res.achieved_hz], [float(f) for f in res.targets_hz])
    return rotor.with_bearings(res.bearings), df


#: the config sections the modal stage reads: sweep jobs equal in these share its tables (pipeline.shared)
SECTIONS = ("rotor", "bearing", "model", "modal", "fit_bearings")


def paper_checks(job: Job, settings: ModalSettings, rotor: Rotor, disc: Discretisation) -> dict[str, pd.DataFrame]:
    """Tables 2-3, Fig. 7 and their convergence table (the paper's uniform cantilever shaft only), Table 4
    (a rotor with blades)."""
    uniform = rotor.shaft.is_uniform  # Tables 2-3, Fig. 7: the paper's checks on its uniform cantilever shaft
    for paper_table in (table2, table3, fig7, table4):
        if (uniform and paper_table is not table4) or (rotor.has_blades and paper_table is table4):
            paper_table(job, settings, rotor, disc)
    if not rotor.has_blades:
        log.info("modal: Table 4 left out: it checks the blades, and this rotor has no blade row")
    if uniform:
        convergence(job, settings, rotor)
    else:
        log.info("modal: Tables 2-3, Fig. 7 and their convergence table left out: they check the paper's uniform "
                 "cantilever shaft, and this rotor's shaft is stepped")
    return {}


def modal_parts(job: Job, settings: ModalSettings, rotor: Rotor, disc: Discretisation,
                model: Callable[[], LinearModel]) -> dict[str, Callable[[], dict[str, pd.DataFrame]]]:
    """The modal stage's independent parts, each writing its tables and returning those the recording
    needs: the paper's checks, the system modes with the Campbell diagram and critical speeds, the
    unbalance response (``model`` gives the rotor's linear model, built once)."""
    return {
        "paper": lambda: paper_checks(job, settings, rotor, disc),
        "campbell": lambda: {"campbell": (system_modes(job, settings, model(), disc, rotor.speed),
                                          campbell(job, settings, model(), disc, rotor.speed))[1]},
        "unbalance": lambda: {"unbalance_response": unbalance(job, settings, model(), rotor)},
    }


def run(job: Job) -> None:
    """The modal-check stage. In a sweep each of its parts (``modal_parts``) is computed by one job and
    taken by the others whose rotor, bearings, model and modal settings are equal (re-stamped with their
    own provenance, ``pipeline.shared``); parallel jobs compute different parts side by side. Every job
    writes its own recording."""
    cfg = job.cfg
    rotor, disc, settings = rotor_from(cfg), discretisation_from(cfg), modal_settings_from(cfg)
    bar = Progress("modal", PART_COUNT + 1 + cfg.fit_bearings, "parts", fmt="{:.0f}")
    if cfg.fit_bearings:  # the bearings refitted first: a job's own tables, never shared
        bar.advance("bearing fit")
        rotor, _ = fit(job, settings, rotor, disc)
    model = functools.cache(lambda: linear_model(rotor, disc))
    parts = {name: counted(bar, name, part) for name, part in modal_parts(job, settings, rotor, disc, model).items()}
    if cfg.fit_bearings:
        tables = {k: v for part in parts.values() for k, v in part().items()}
    else:
        tables = shared_parts(job, "modal", SECTIONS, parts)
    bar.advance("recording")
    record(job, settings, model(), rotor, disc, tables["campbell"], tables["unbalance_response"])
    bar.close()


#: how many parts ``modal_parts`` has
PART_COUNT = 3


def counted(bar: Progress, name: str, part: Callable[[], dict[str, pd.DataFrame]]):
    """``part``, advancing ``bar`` when it starts."""
    def run() -> dict[str, pd.DataFrame]:
        bar.advance(name)
        return part()
    return run
