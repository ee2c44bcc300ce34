"""Modal-check stage: Tables 2-4, Fig. 7 (the spinning tip-disk cantilever), system modes, the bladed
rotor's Campbell diagram and critical speeds, unbalance response (Fig. 6) and mode shapes (Fig. 5),
written as Parquet tables and one ``modal.rrd``."""

from __future__ import annotations

import logging

import numpy as np
import pandas as pd
import rerun as rr
import rerun.blueprint as rrb

from solvers import beam_reference, geometry, modal
from solvers.beam_exact import cantilever_tip_body_xi, spinning_tip_disk_xi
from solvers.blades import blade_forms, clamped_blade_frequencies, critical_tip_loads, critical_tip_loads_tipload_basis
from solvers.cantilever import tip_body_xi, tip_disk_campbell
from solvers.fit import fit_bearing_stiffness
from solvers.params import Rotor
from solvers.stability import NEUTRAL_LOG_DECREMENT
from solvers.system import LinearModel

from .. import paper_values
from ..build import RPM, Discretisation, blade_basis_for, discretisation_from, grid_rpm, linear_model, rotor_from
from ..context import Job
from ..io.recording import recording, send_series
from ..shared import SharedStage

log = logging.getLogger(__name__)
MODES = 6


def _nearest_row(value: float, mode: int, exact: dict[float, np.ndarray]) -> float:
    """The mass ratio whose exact xi of this mode is nearest a printed value."""
    keys = list(exact)
    errs = [abs(exact[k][mode - 1] / value - 1.0) for k in keys]
    return keys[int(np.argmin(errs))]


def table2(job: Job, rotor: Rotor, disc: Discretisation) -> pd.DataFrame:
    """Table 2: cantilever shaft with a point tip mass, ours vs exact vs printed."""
    cfg = job.cfg.modal
    ratios = sorted(set(float(a) for a in cfg.table2_mass_ratios) | set(paper_values.TABLE2))
    exact = {a: cantilever_tip_body_xi(a, 0.0, MODES) for a in ratios}
    rows = []
    for a in ratios:
        ours = tip_body_xi(rotor.shaft, a, 0.0, basis=disc.shaft_basis, modes=disc.shaft_modes, count=MODES)
        printed = paper_values.TABLE2.get(a, (np.nan,) * MODES)
        for k in range(MODES):
            p = printed[k]
            rows.append({
                "mass_ratio": a, "mode": k + 1, "xi_model": ours[k], "xi_exact": exact[a][k],
                "rel_error_model": ours[k] / exact[a][k] - 1.0, "xi_paper": p,
                "rel_error_paper": p / exact[a][k] - 1.0,
                "paper_value_matches_ratio": _nearest_row(p, k + 1, exact) if np.isfinite(p) else np.nan,
            })
    df = pd.DataFrame(rows)
    job.table("table2", df, units={
        "mass_ratio": "-", "mode": "-", "xi_model": "-", "xi_exact": "-", "rel_error_model": "-",
        "xi_paper": "-", "rel_error_paper": "-", "paper_value_matches_ratio": "-"},
        description="Table 2: xi = omega l^2 sqrt(rhoA/EI) of a clamped shaft with a tip mass M_D = "
                    "mass_ratio * M_s; model = Rayleigh-Ritz with the configured basis and mode count; "
                    "exact = clamped-free Euler-Bernoulli frequency equation; paper = printed value in the "
                    "row labelled mass_ratio; paper_value_matches_ratio = the mass ratio whose exact value "
                    "is nearest the printed one (row-label check).",
        extra={"basis": disc.shaft_basis, "shaft_modes": disc.shaft_modes})
    return df


def table3(job: Job, rotor: Rotor, disc: Discretisation) -> pd.DataFrame:
    """Table 3: tip mass and rotary inertia; the paper's basis next to the Legendre basis."""
    cfg = job.cfg.modal
    a = float(cfg.table3_mass_ratio)
    ratios = sorted(set(float(b) for b in cfg.table3_inertia_ratios) | set(paper_values.TABLE3))
    rows = []
    for b in ratios:
        exact = cantilever_tip_body_xi(a, b, MODES)
        paper_basis = tip_body_xi(rotor.shaft, a, b, basis="paper", modes=disc.shaft_modes, count=MODES)
        legendre = tip_body_xi(rotor.shaft, a, b, basis="legendre", modes=disc.shaft_modes, count=MODES)
        printed = paper_values.TABLE3.get(b, (np.nan,) * MODES) if a == 15.0 else (np.nan,) * MODES
        for k in range(MODES):
            rows.append({
                "inertia_ratio": b, "mode": k + 1, "xi_exact": exact[k],
                "xi_paper_basis": paper_basis[k], "rel_error_paper_basis": paper_basis[k] / exact[k] - 1.0,
                "xi_legendre_basis": legendre[k], "rel_error_legendre_basis": legendre[k] / exact[k] - 1.0,
                "xi_paper": printed[k], "rel_error_paper": printed[k] / exact[k] - 1.0,
            })
    df = pd.DataFrame(rows)
    job.table("table3", df, units={c: "-" for c in df.columns},
              description=f"Table 3: xi of a clamped shaft with a tip body M_D = {a:g} M_s and J_D = "
                          "inertia_ratio * (rho A l^3)_s. The paper's basis has W''(l) = 0 for every function "
                          "and cannot carry the tip moment (slow convergence); the Legendre basis can.",
              extra={"mass_ratio": a, "shaft_modes": disc.shaft_modes})
    return df


FIG7_MODES = 2  # first and second flex modes, as the paper's Fig. 7


def fig7(job: Job, rotor: Rotor, disc: Discretisation) -> pd.DataFrame:
    """Fig. 7: forward and backward whirl of the first two flex modes of the cantilever shaft with a
    spinning tip disk, against spin; the paper's basis next to the Legendre basis and the exact
    frequency equation (beam_exact.spinning_tip_disk_xi)."""
    cfg = job.cfg.modal
    a, b, bp = float(cfg.fig7_mass_ratio), float(cfg.fig7_inertia_ratio), float(cfg.fig7_polar_ratio)
    spins = np.linspace(0.0, float(cfg.fig7_max_speed), int(cfg.fig7_points))
    models = {kind: tip_disk_campbell(rotor.shaft, a, b, bp, spins, basis=kind, modes=disc.shaft_modes,
                                      count=FIG7_MODES) for kind in ("paper", "legendre")}
    ref = models["paper"]
    exact = {(fam, s): spinning_tip_disk_xi(a, b, bp, s, fam, FIG7_MODES) for fam in ("forward", "backward")
             for s in spins}
    rows = []
    for i in range(ref["speed"].size):
        fam, mode, s = str(ref["family"][i]), int(ref["mode"][i]), float(ref["speed"][i])
        x = exact[(fam, s)][mode - 1]
        row = {"spin": s, "family": fam, "mode": mode, "xi_exact": x}
        for kind, c in models.items():
            j = np.flatnonzero((c["speed"] == s) & (c["family"] == fam) & (c["mode"] == mode))[0]
            row[f"xi_{kind}_basis"] = c["frequency"][j]
            row[f"rel_error_{kind}_basis"] = c["frequency"][j] / x - 1.0
            row[f"whirl_{kind}_basis"] = c["whirl"][j]
        rows.append(row)
    df = pd.DataFrame(rows)
    job.table("fig7", df, units={c: "-" for c in df.columns},
              description=f"Fig. 7: whirl frequency parameters xi = omega l^2 sqrt(rho A / EI) of the first two "
                          f"flex modes of the clamped shaft with a spinning tip disk (M_D = {a:g} M_s, J_p = {bp:g} "
                          f"(rho A l^3)_s, J_D = {b:g} (rho A l^3)_s) against the spin s = Omega l^2 sqrt(rho A / "
                          "EI); forward and backward branches followed from rest; exact = the tip-body frequency "
                          "equation with the disk's gyroscopic moment (J_D - J_p Omega / omega).",
              extra={"mass_ratio": a, "inertia_ratio": b, "polar_ratio": bp, "shaft_modes": disc.shaft_modes})
    return df


def convergence(job: Job, rotor: Rotor) -> pd.DataFrame:
    """Error of xi against exact as the shaft mode count grows, both bases, for the Table 2 row
    M_D/M_s = 1 and the Table 3 row J_D = 0.5 at M_D/M_s = 15."""
    cases = [("table2", 1.0, 0.0), ("table3", float(job.cfg.modal.table3_mass_ratio), 0.5)]
    rows = []
    for name, a, b in cases:
        exact = cantilever_tip_body_xi(a, b, MODES)
        for basis in ("paper", "legendre"):
            for m in job.cfg.modal.convergence_mode_counts:
                xi = tip_body_xi(rotor.shaft, a, b, basis=basis, modes=int(m), count=MODES)
                for k in range(MODES):
                    rows.append({"case": name, "mass_ratio": a, "inertia_ratio": b, "basis": basis,
                                 "shaft_modes": int(m), "mode": k + 1, "xi": xi[k], "xi_exact": exact[k],
                                 "rel_error": xi[k] / exact[k] - 1.0})
    df = pd.DataFrame(rows)
    job.table("convergence", df, units={c: "-" for c in df.columns},
              description="Convergence of xi with the shaft mode count m for both bases (NaN: mode "
                          "beyond the m functions).")
    return df


def mode_kind(share: float, whirl: float, nd: int, threshold: float) -> str:
    """'shaft bending' (shaft-dominated), else 'blade <k>ND'."""
    if share >= threshold:
        return "shaft bending"
    return f"blade {nd}ND" if nd >= 0 else "blade"


def mode_rows(model: LinearModel, speed: float, threshold: float, fmax: float,
              ms: modal.ModeSet | None = None) -> list[dict]:
    """One row per mode below ``fmax`` [Hz] at ``speed`` [rad/s], named and classified."""
    ms = ms if ms is not None else modal.modes(model, speed, min_shaft_share=threshold)
    nd = modal.nodal_diameter(model, ms.shapes)
    rows = []
    for i in np.flatnonzero(ms.frequency <= fmax):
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


def table4(job: Job, rotor: Rotor, disc: Discretisation) -> pd.DataFrame:
    """Table 4: one blade clamped at the disk, stationary and rotating, against the Chebyshev reference."""
    cfg = job.cfg.modal
    b = rotor.blades
    speed = float(cfg.table4_speed_rpm) * RPM
    scale = np.sqrt(b.bending_stiffness / b.mass_per_length) / b.length**2  # omega per unit xi [rad/s]
    forms = blade_forms(b, blade_basis_for(disc, rotor))
    n = disc.blade_modes
    count = min(n, MODES)
    ref_args = (b.length, b.root_radius, b.bending_stiffness, b.mass_per_length)
    pts = int(cfg.reference_points)
    kappa = np.cos(b.stagger) ** 2
    ref = {
        "w0": beam_reference.rotating_cantilever_frequencies(*ref_args, 0.0, n=pts, count=MODES),
        "w_flap": beam_reference.rotating_cantilever_frequencies(*ref_args, speed, n=pts, count=MODES),
        "w_inplane": beam_reference.rotating_cantilever_frequencies(*ref_args, speed, kappa=kappa, n=pts,
                                                                    count=MODES),
        "p_rot": beam_reference.critical_compressive_loads(*ref_args, speed, n=pts, count=MODES),
    }
    w0m = _pad(clamped_blade_frequencies(forms, 0.0), MODES)
    wrm = _pad(clamped_blade_frequencies(forms, speed, spin_softening=disc.spin_softening), MODES)
    p0m = _pad(critical_tip_loads(forms, 0.0), MODES)
    prm = _pad(critical_tip_loads(forms, speed, disc.spin_softening), MODES)
    ptl = _pad(critical_tip_loads_tipload_basis(b, n, speed, disc.spin_softening), MODES)
    ptl0 = _pad(critical_tip_loads_tipload_basis(b, n, 0.0), MODES)
    p0_exact = np.array([((2 * k - 1) * np.pi / (2 * b.length)) ** 2 * b.bending_stiffness
                         for k in range(1, MODES + 1)])
    xi_exact = cantilever_tip_body_xi(0.0, 0.0, MODES)
    rows = []
    for k in range(MODES):
        pv = paper_values.TABLE4[k + 1]
        rows.append({
            "mode": k + 1,
            "xi_stationary_model": w0m[k] / scale, "xi_stationary_exact": xi_exact[k], "xi_stationary_paper": pv[0],
            "hz_stationary_model": w0m[k] / (2 * np.pi), "hz_stationary_paper": pv[1],
            "xi_rotating_model": wrm[k] / scale, "xi_rotating_reference_flapwise": ref["w_flap"][k] / scale,
            "xi_rotating_reference_inplane": ref["w_inplane"][k] / scale, "xi_rotating_paper": pv[2],
            "hz_rotating_model": wrm[k] / (2 * np.pi), "hz_rotating_reference_flapwise": ref["w_flap"][k] / (2 * np.pi),
            "hz_rotating_paper": pv[3],
            "buckling_stationary_model": p0m[k], "buckling_stationary_tipload_basis": ptl0[k],
            "buckling_stationary_exact": p0_exact[k],
            "buckling_stationary_paper": pv[4] * 1e6,
            "buckling_rotating_model": prm[k], "buckling_rotating_tipload_basis": ptl[k],
            "buckling_rotating_reference": ref["p_rot"][k], "buckling_rotating_paper": pv[5] * 1e6,
        })
    df = pd.DataFrame(rows)
    southwell = (ref["w_flap"][0] ** 2 - ref["w0"][0] ** 2) / speed**2
    implied_ei_over_rhoa = (2 * np.pi * paper_values.TABLE4[1][1] / paper_values.TABLE4[1][0] * b.length**2) ** 2
    implied_ei = paper_values.TABLE4[1][4] * 1e6 * (2 * b.length / np.pi) ** 2
    units = {c: ("Hz" if c.startswith("hz") else "N" if c.startswith("buckling") else "-") for c in df.columns}
    job.table("table4", df, units=units,
              description="Table 4: one blade clamped at the disk top, stationary and at table4_speed_rpm. model = "
                          f"Rayleigh-Ritz, {disc.blade_basis} basis, n = {n} (NaN beyond n); reference = Chebyshev "
                          f"collocation ({pts} points), flapwise (tension only) and in-plane (with spin softening "
                          "cos^2 beta); stationary exact = clamped-free beam and (2k-1)^2 pi^2 EI / (4 L^2).",
              extra={"speed_rpm": float(cfg.table4_speed_rpm), "southwell_phi1": southwell,
                     "table1_ei_over_rhoa": b.bending_stiffness / b.mass_per_length,
                     "paper_implied_ei_over_rhoa": implied_ei_over_rhoa,
                     "table1_ei": b.bending_stiffness, "paper_implied_ei": implied_ei, "blade_modes": count})
    return df


def _pad(x: np.ndarray, n: int) -> np.ndarray:
    out = np.full(n, np.nan)
    out[: min(n, len(x))] = x[:n]
    return out


def system_modes(job: Job, model: LinearModel, operating: float) -> pd.DataFrame:
    cfg = job.cfg.modal
    rows = []
    for speed in (0.0, operating):
        rows += mode_rows(model, speed, float(cfg.min_shaft_share), float(cfg.campbell_max_hz))
    df = pd.DataFrame(rows)
    job.table("system_modes", df, units=MODE_UNITS,
              description="Complex modes of the rotor model (model.blades, model.blade_angles) at rest and at "
                          "the operating speed, below modal.campbell_max_hz; shaft_share = shaft part of the "
                          "modal kinetic energy; whirl = forward minus backward share of the shaft kinetic "
                          "energy (+1 forward circular, -1 backward); nodal_diameter of the blade motion.",
              extra={"blades": job.cfg.model.blades, "blade_angles": job.cfg.model.blade_angles})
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


def campbell(job: Job, model: LinearModel) -> tuple[pd.DataFrame, pd.DataFrame]:
    cfg = job.cfg.modal
    top = float(cfg.campbell_max_rpm) * RPM
    speeds = np.linspace(0.0, top, int(cfg.campbell_points))
    share = float(cfg.min_shaft_share)
    sets = modal.mode_sets(model, speeds, share)
    c = modal.campbell(model, speeds, int(cfg.campbell_modes), share, sets=sets)
    df = pd.DataFrame({"speed_rpm": grid_rpm(c["speed"]), "family": c["family"], "mode": c["mode"],
                       "frequency_hz": c["frequency"], "log_decrement": c["log_decrement"], "whirl": c["whirl"]})
    unstable = unstable_branches(df)
    if unstable:
        hint = (" The frozen blade angles (model.blade_angles=frozen, the paper's model) give a spurious negative "
                "stiffness at speed; model.blade_angles=coleman is exact (docs/paper-notes.md, 'Blade angles')."
                if job.cfg.model.blade_angles == "frozen" else "")
        log.warning("modal: Campbell branches with negative log decrement: %s.%s", "; ".join(unstable), hint)
    job.table("campbell", df, units={"speed_rpm": "rpm", "family": "-", "mode": "-", "frequency_hz": "Hz",
                                     "log_decrement": "-", "whirl": "-"},
              description="Campbell diagram of the bladed rotor: whirl frequencies of the first shaft-dominated "
                          "forward and backward modes (shaft share >= modal.min_shaft_share), each followed as "
                          "a branch by continuity of its signed whirl frequency and shaft mode shape; family and "
                          "mode name the branch (by its whirl once decided, numbered by frequency at rest), whirl "
                          "(+1 forward, -1 backward) says how it whirls at each speed (a backward branch that "
                          "passes through zero frequency turns forward).",
              extra={"blade_angles": job.cfg.model.blade_angles, "unstable_branches": unstable})
    allrows = []
    for w, ms in zip(speeds, sets):
        allrows += mode_rows(model, w, share, float(cfg.campbell_max_hz), ms)
    job.table("campbell_all", pd.DataFrame(allrows), units=MODE_UNITS,
              description="Every mode below modal.campbell_max_hz at each Campbell speed, named (shaft bending / "
                          "blade kND), for the full Campbell diagram of the bladed rotor.")
    crit = []
    for fam in ("forward", "backward"):
        for mode, w in modal.critical_speeds(model, top, fam, int(cfg.campbell_modes), min_shaft_share=share,
                                             speeds=speeds, sets=sets):
            crit.append({"family": fam, "mode": mode, "speed_rpm": w / RPM, "frequency_hz": w / (2 * np.pi)})
    cdf = pd.DataFrame(crit, columns=["family", "mode", "speed_rpm", "frequency_hz"])
    job.table("critical_speeds", cdf, units={"family": "-", "mode": "-", "speed_rpm": "rpm", "frequency_hz": "Hz"},
              description="Speeds where a whirl frequency crosses the 1X line, root-found (Brent) between "
                          "Campbell grid points, within the Campbell speed range.")
    return df, cdf


def unbalance(job: Job, model: LinearModel, rotor: Rotor) -> pd.DataFrame:
    cfg = job.cfg.modal
    speeds = np.linspace(0.0, float(cfg.unbalance_max_rpm) * RPM, int(cfg.unbalance_points))[1:]
    station = next(b for b in rotor.bearings if b.name == cfg.unbalance_station)
    ub = rotor.unbalance
    f = modal.unbalance_response(model, speeds, ub.moment, ub.phase, ub.axial_offset)
    uv = f @ model.station(station.position).T
    disk = f @ model.station(rotor.shaft.length).T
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


def fit(job: Job, rotor: Rotor, disc: Discretisation) -> tuple[Rotor, pd.DataFrame]:
    cfg = job.cfg.modal
    res = fit_bearing_stiffness(rotor, lambda r: linear_model(r, disc), list(cfg.fit_free), list(cfg.fit_targets_hz),
                                float(cfg.min_shaft_share))
    before = {b.name: b.stiffness[0, 0] for b in rotor.bearings}
    rows = [{"bearing": b.name, "position": b.position, "stiffness_before": before[b.name],
             "stiffness_after": b.stiffness[0, 0], "free": b.name in cfg.fit_free} for b in res.bearings]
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


def blueprint(mode_count: int) -> rrb.Blueprint:
    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Vertical(
                rrb.TimeSeriesView(origin="/campbell", name="Campbell diagram [Hz] vs speed [rpm]"),
                rrb.TimeSeriesView(origin="/unbalance", name="Unbalance response at the station [m]"),
            ),
            rrb.Grid(*[rrb.Spatial3DView(origin=f"/modes/mode_{k}", name=f"Mode {k} (Fig. 5)")
                       for k in range(1, mode_count + 1)]),
            column_shares=[1, 1],
        ),
        collapse_panels=True,
    )


def record(job: Job, model: LinearModel, rotor: Rotor, disc: Discretisation, camp: pd.DataFrame,
           unb: pd.DataFrame) -> None:
    """Curves on the 'speed_rpm' timeline and mode shapes as 3D line strips, one .rrd."""
    path = job.out_dir / "modal.rrd"
    bp = blueprint(int(job.cfg.modal.mode_shape_count))
    with recording(path, "tiprub", job.recording_id, bp, job.meta) as rec:
        for (fam, mode), g in camp.groupby(["family", "mode"]):
            send_series(rec, f"campbell/{fam}_{mode}", "speed_rpm", g.speed_rpm.round().to_numpy(),
                        g.frequency_hz.to_numpy(), sequence=True)
        rpm = np.unique(camp.speed_rpm.round().to_numpy())
        send_series(rec, "campbell/1X", "speed_rpm", rpm, rpm / 60.0, sequence=True)
        for col in ("u_amplitude", "v_amplitude"):
            send_series(rec, f"unbalance/{col}", "speed_rpm", unb.speed_rpm.round().to_numpy(),
                        unb[col].to_numpy(), sequence=True)
        log_mode_shapes(rec, model, rotor, disc, int(job.cfg.modal.mode_shape_count),
                        float(job.cfg.modal.min_shaft_share))
    job.written.append(path)


def log_mode_shapes(rec: rr.RecordingStream, model: LinearModel, rotor: Rotor, disc: Discretisation,
                    count: int, threshold: float) -> None:
    """Each mode at rest (Fig. 5): shaft line, disk rim, blades (flexible model) and the disk-centre
    orbit; displacements scaled so that the largest is 0.3 m. Shaft-dominated modes first."""
    ms = modal.modes(model, 0.0, min_shaft_share=threshold)
    order = np.concatenate([np.flatnonzero(ms.shaft_share >= threshold), np.flatnonzero(ms.shaft_share < threshold)])
    z = np.linspace(0.0, rotor.shaft.length, 60)
    ns = 2 * model.basis.size
    flexible = model.blade_count > 0
    bb = blade_basis_for(disc, rotor) if flexible else None
    t = np.linspace(0.0, 2 * np.pi, 49)
    for rank, i in enumerate(order[:count]):
        shape = ms.shapes[:, i]
        phys = shape if model.to_physical is None else model.to_physical @ shape
        f_shaft = phys[:ns]
        line_c = geometry.shaft_line(model.basis, f_shaft, z)
        c, sl = geometry.disk_state(model.basis, f_shaft)
        peak = max(np.abs(line_c[:, :2]).max(), np.abs(sl).max() * rotor.blades.tip_radius)
        blades = model.physical_blades(shape[:, None])[:, :, 0] if flexible else None
        if flexible:
            peak = max(peak, np.abs(blades @ bb.evaluate(np.linspace(0, rotor.blades.length, 12))).max())
        scale = 0.3 / max(peak, 1e-30)
        base = f"modes/mode_{rank + 1}"
        kind = "shaft bending" if ms.shaft_share[i] >= threshold else "blade"
        label = f"mode {rank + 1} ({kind}): {ms.frequency[i]:.3f} Hz, whirl {ms.whirl[i]:+.2f}"
        rec.log(f"{base}/undeformed", rr.LineStrips3D([np.column_stack([0 * z, 0 * z, z])], colors=[[128, 128, 128]]),
                static=True)
        rec.log(f"{base}/shaft", rr.LineStrips3D([geometry.shaft_line(model.basis, f_shaft.real, z, scale)],
                                                 labels=[label], colors=[[30, 144, 255]]), static=True)
        rec.log(f"{base}/disk", rr.LineStrips3D([geometry.disk_rim(rotor, c.real, sl.real, scale=scale)],
                                                colors=[[200, 200, 50]]), static=True)
        orbit = np.array([(scale * c * np.exp(1j * a)).real for a in t])
        rec.log(f"{base}/disk_orbit", rr.LineStrips3D([np.column_stack([orbit, np.full(len(t), rotor.shaft.length)])],
                                                      colors=[[255, 140, 0]]), static=True)
        if flexible:
            lines = geometry.blade_lines(rotor, bb, c.real, sl.real, blades.real, 0.0, scale=scale)
            rec.log(f"{base}/blades", rr.LineStrips3D(list(lines), colors=[[220, 60, 60]]), static=True)
        pts = [(0.0, 0.0, b.position) for b in rotor.bearings]
        rec.log(f"{base}/bearings", rr.Points3D(pts, radii=0.03, labels=[b.name for b in rotor.bearings]),
                static=True)


#: the config sections the modal stage reads: sweep jobs equal in these share its tables (pipeline.shared)
SECTIONS = ("rotor", "bearing", "model", "modal", "fit_bearings")


def run(job: Job) -> None:
    """The modal-check stage. In a sweep, a job whose rotor, bearings, model and modal settings equal
    an earlier job's takes that job's tables (re-stamped with its own provenance) and only rewrites
    the recording."""
    cfg = job.cfg
    rotor = rotor_from(cfg)
    disc = discretisation_from(cfg)
    shared = SharedStage(job, "modal", SECTIONS)
    if not cfg.fit_bearings and (tables := shared.load()) is not None:
        log.info("modal: tables shared from job %s (same %s)", shared.origin, ", ".join(SECTIONS))
        record(job, linear_model(rotor, disc), rotor, disc, tables["campbell"], tables["unbalance_response"])
        return
    first = len(job.written)
    if cfg.fit_bearings:
        rotor, _ = fit(job, rotor, disc)
    table2(job, rotor, disc)
    table3(job, rotor, disc)
    fig7(job, rotor, disc)
    table4(job, rotor, disc)
    convergence(job, rotor)
    model = linear_model(rotor, disc)
    system_modes(job, model, float(cfg.rotor.speed_rpm) * RPM)
    camp, _ = campbell(job, model)
    unb = unbalance(job, model, rotor)
    record(job, model, rotor, disc, camp, unb)
    if not cfg.fit_bearings:
        shared.publish([p for p in job.written[first:] if p.suffix == ".parquet"])
