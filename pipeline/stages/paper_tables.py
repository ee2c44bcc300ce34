"""The modal check against the paper and the exact references: Table 2 (cantilever shaft with a tip mass),
Table 3 (tip mass and rotary inertia), Fig. 7 (the spinning tip-disk cantilever), Table 4 (one blade,
stationary and rotating) and the convergence with the shaft mode count. Each table puts the model's
values next to an independent reference (exact frequency equations, a Chebyshev collocation) and the
printed values, with the row each printed value really belongs to (docs/paper-notes.md)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from solvers import beam_reference, blades
from solvers.beam_exact import cantilever_tip_body_xi, spinning_tip_disk_xi
from solvers.cantilever import tip_body_xi, tip_disk_campbell
from solvers.params import Rotor

from .. import paper_values
from ..build import RPM, Discretisation, blade_basis_for
from ..context import Job
from ..settings import ModalSettings

#: modes of each table (the paper prints six)
MODES = 6


def _nearest_row(value: float, mode: int, exact: dict[float, np.ndarray]) -> float:
    """The mass ratio whose exact xi of this mode is nearest a printed value."""
    keys = list(exact)
    errs = [abs(exact[k][mode - 1] / value - 1.0) for k in keys]
    return keys[int(np.argmin(errs))]



def table2(job: Job, settings: ModalSettings, rotor: Rotor, disc: Discretisation) -> pd.DataFrame:
    """Table 2: cantilever shaft with a point tip mass, ours vs exact vs printed."""
    ratios = sorted(set(float(a) for a in settings.table2_mass_ratios) | set(paper_values.TABLE2))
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



def table3(job: Job, settings: ModalSettings, rotor: Rotor, disc: Discretisation) -> pd.DataFrame:
    """Table 3: tip mass and rotary inertia; the paper's basis next to the Legendre basis."""
    a = float(settings.table3_mass_ratio)
    ratios = sorted(set(float(b) for b in settings.table3_inertia_ratios) | set(paper_values.TABLE3))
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


def fig7(job: Job, settings: ModalSettings, rotor: Rotor, disc: Discretisation) -> pd.DataFrame:
    """Fig. 7: forward and backward whirl of the first two flex modes of the cantilever shaft with a
    spinning tip disk, against spin; the paper's basis next to the Legendre basis and the exact
    frequency equation (beam_exact.spinning_tip_disk_xi)."""
    a, b, bp = float(settings.fig7_mass_ratio), float(settings.fig7_inertia_ratio), float(settings.fig7_polar_ratio)
    spins = np.linspace(0.0, float(settings.fig7_max_speed), int(settings.fig7_points))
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



def convergence(job: Job, settings: ModalSettings, rotor: Rotor) -> pd.DataFrame:
    """Error of xi against exact as the shaft mode count grows, both bases, for the Table 2 row
    M_D/M_s = 1 and the Table 3 row J_D = 0.5 at M_D/M_s = 15."""
    cases = [("table2", 1.0, 0.0), ("table3", float(settings.table3_mass_ratio), 0.5)]
    rows = []
    for name, a, b in cases:
        exact = cantilever_tip_body_xi(a, b, MODES)
        for basis in ("paper", "legendre"):
            for m in settings.convergence_mode_counts:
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



def blade_reference(b, speed: float, points: int) -> dict[str, np.ndarray]:
    """The Chebyshev reference of one clamped blade (``beam_reference``): frequencies [rad/s] at rest, at
    the spin ``speed`` [rad/s] flapwise (tension only) and in-plane (with the spin softening cos^2 beta),
    and the critical compressive tip loads [N] at the spin."""
    beam = beam_reference.RotatingBeam.of(b)
    kappa = np.cos(b.stagger) ** 2
    return {
        "w0": beam_reference.rotating_cantilever_frequencies(beam, 0.0, n=points, count=MODES),
        "w_flap": beam_reference.rotating_cantilever_frequencies(beam, speed, n=points, count=MODES),
        "w_inplane": beam_reference.rotating_cantilever_frequencies(beam, speed, kappa=kappa, n=points, count=MODES),
        "p_rot": beam_reference.critical_compressive_loads(beam, speed, n=points, count=MODES),
    }


def blade_model(rotor: Rotor, disc: Discretisation, speed: float) -> dict[str, np.ndarray]:
    """The model's clamped blade (Rayleigh-Ritz, the configured basis and n): frequencies [rad/s] at rest
    and at the spin ``speed`` [rad/s], critical tip loads [N] at both with the geometric basis and the
    F_a-dependent tip_load basis of Eq. (13), each padded to MODES."""
    b, n = rotor.blades, disc.blade_modes
    forms = blades.blade_forms(b, blade_basis_for(disc, rotor))
    return {
        "w0": _pad(blades.clamped_blade_frequencies(forms, 0.0), MODES),
        "w_rot": _pad(blades.clamped_blade_frequencies(forms, speed, spin_softening=disc.spin_softening), MODES),
        "p0": _pad(blades.critical_tip_loads(forms, 0.0), MODES),
        "p_rot": _pad(blades.critical_tip_loads(forms, speed, disc.spin_softening), MODES),
        "p0_tipload": _pad(blades.critical_tip_loads_tipload_basis(b, n, 0.0), MODES),
        "p_rot_tipload": _pad(blades.critical_tip_loads_tipload_basis(b, n, speed, disc.spin_softening), MODES),
    }


def table4_rows(model: dict, ref: dict, scale: float, p0_exact: np.ndarray) -> list[dict]:
    """Table 4's rows: the model, the references and the printed values, per mode."""
    xi_exact = cantilever_tip_body_xi(0.0, 0.0, MODES)
    rows = []
    for k in range(MODES):
        pv = paper_values.TABLE4[k + 1]
        rows.append({
            "mode": k + 1,
            "xi_stationary_model": model["w0"][k] / scale, "xi_stationary_exact": xi_exact[k],
            "xi_stationary_paper": pv[0], "hz_stationary_model": model["w0"][k] / (2 * np.pi),
            "hz_stationary_paper": pv[1],
            "xi_rotating_model": model["w_rot"][k] / scale, "xi_rotating_reference_flapwise": ref["w_flap"][k] / scale,
            "xi_rotating_reference_inplane": ref["w_inplane"][k] / scale, "xi_rotating_paper": pv[2],
            "hz_rotating_model": model["w_rot"][k] / (2 * np.pi),
            "hz_rotating_reference_flapwise": ref["w_flap"][k] / (2 * np.pi), "hz_rotating_paper": pv[3],
            "buckling_stationary_model": model["p0"][k], "buckling_stationary_tipload_basis": model["p0_tipload"][k],
            "buckling_stationary_exact": p0_exact[k], "buckling_stationary_paper": pv[4] * 1e6,
            "buckling_rotating_model": model["p_rot"][k], "buckling_rotating_tipload_basis": model["p_rot_tipload"][k],
            "buckling_rotating_reference": ref["p_rot"][k], "buckling_rotating_paper": pv[5] * 1e6,
        })
    return rows


def table4(job: Job, settings: ModalSettings, rotor: Rotor, disc: Discretisation) -> pd.DataFrame:
    """Table 4: one blade clamped at the disk, stationary and rotating, against the Chebyshev reference,
    the exact clamped-free beam and Euler column, and the printed values; in the metadata Southwell's
    coefficient and the EI the printed values imply."""
    b = rotor.blades
    speed = float(settings.table4_speed_rpm) * RPM
    pts = int(settings.reference_points)
    ref = blade_reference(b, speed, pts)
    df = pd.DataFrame(table4_rows(blade_model(rotor, disc, speed), ref, blades.frequency_scale(b),
                                  blades.euler_tip_loads(b, MODES)))
    units = {c: ("Hz" if c.startswith("hz") else "N" if c.startswith("buckling") else "-") for c in df.columns}
    first = paper_values.TABLE4[1]
    job.table("table4", df, units=units,
              description="Table 4: one blade clamped at the disk top, stationary and at table4_speed_rpm. model = "
                          f"Rayleigh-Ritz, {disc.blade_basis} basis, n = {disc.blade_modes} (NaN beyond n); reference "
                          f"= Chebyshev collocation ({pts} points), flapwise (tension only) and in-plane (with spin "
                          "softening cos^2 beta); stationary exact = clamped-free beam and (2k-1)^2 pi^2 EI / (4 L^2).",
              extra={"speed_rpm": float(settings.table4_speed_rpm),
                     "southwell_phi1": blades.southwell_coefficient(ref["w0"][0], ref["w_flap"][0], speed),
                     "table1_ei_over_rhoa": b.bending_stiffness / b.mass_per_length,
                     "paper_implied_ei_over_rhoa": blades.implied_bending_ratio(first[0], first[1], b.length),
                     "table1_ei": b.bending_stiffness,
                     "paper_implied_ei": blades.implied_bending_stiffness(first[4] * 1e6, b.length),
                     "blade_modes": min(disc.blade_modes, MODES)})
    return df


def _pad(x: np.ndarray, n: int) -> np.ndarray:
    out = np.full(n, np.nan)
    out[: min(n, len(x))] = x[:n]
    return out
