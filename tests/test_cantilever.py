"""Tables 2-3 against the exact clamped-free beam with a tip mass and rotary inertia."""

import numpy as np
import pytest

from pipeline import paper_values
from solvers.beam_exact import cantilever_tip_body_xi
from solvers.cantilever import tip_body_xi
from solvers.params import Shaft

SHAFT = Shaft.uniform(length=3.5, outer_radius=0.07, inner_radius=0.055, density=7833.0, youngs_modulus=200e9)


def test_exact_reference_bare_cantilever():
    """(beta_n L)^2 of the clamped-free beam: 1.875104, 4.694091, 7.854757, 10.995541 (handbook)."""
    lam = np.array([1.87510407, 4.69409113, 7.85475744, 10.99554073])
    np.testing.assert_allclose(cantilever_tip_body_xi(0.0, 0.0, 4), lam**2, rtol=1e-8)


def test_exact_reference_tip_mass_against_rayleigh_limit():
    """A heavy tip mass on a light beam: omega^2 -> 3EI/(l^3 (M + 0.2357 m)) (Rayleigh)."""
    a = 200.0
    xi1 = cantilever_tip_body_xi(a, 0.0, 1)[0]
    assert xi1 == pytest.approx(np.sqrt(3.0 / (a + 0.2357)), rel=1e-4)


def test_exact_reference_tip_inertia_limit():
    """Huge tip mass and inertia: the second frequency tends to the tip-rotation mode of a
    massless cantilever, omega^2 = (12 - 6^2/4... ) i.e. the 2x2 eigenproblem of the tip stiffness."""
    a, b = 1e4, 1e2
    k = np.array([[12.0, -6.0], [-6.0, 4.0]])  # tip stiffness / (EI/l^3), coordinates (w, l w')
    m = np.diag([a, b])  # in units of rho A l
    w2 = np.sort(np.linalg.eigvals(np.linalg.solve(m, k)).real)
    np.testing.assert_allclose(cantilever_tip_body_xi(a, b, 2), np.sqrt(w2), rtol=2e-3)


@pytest.mark.parametrize("a", sorted(set(paper_values.TABLE2) | {0.0}))
def test_table2_paper_basis_within_half_percent(a):
    ours = tip_body_xi(SHAFT, a, 0.0, basis="paper", modes=6, count=3)
    exact = cantilever_tip_body_xi(a, 0.0, 3)
    np.testing.assert_array_less(np.abs(ours / exact - 1.0), 5e-3)
    assert np.all(ours >= exact * (1 - 1e-12)), "Rayleigh-Ritz gives upper bounds"


@pytest.mark.parametrize("b", sorted(paper_values.TABLE3))
def test_table3_legendre_basis_within_half_percent(b):
    ours = tip_body_xi(SHAFT, 15.0, b, basis="legendre", modes=6, count=3)
    exact = cantilever_tip_body_xi(15.0, b, 3)
    np.testing.assert_array_less(np.abs(ours / exact - 1.0), 5e-3)


def test_table3_paper_basis_converges_slowly():
    """W_m''(l) = 0: with rotary inertia the paper's basis is still > 1 % off at m = 24."""
    exact = cantilever_tip_body_xi(15.0, 0.5, 3)
    errs = [tip_body_xi(SHAFT, 15.0, 0.5, basis="paper", modes=m, count=3)[1] / exact[1] - 1 for m in (6, 12, 24)]
    assert errs[0] > errs[1] > errs[2] > 0.01


@pytest.mark.parametrize("basis", ["paper", "legendre"])
def test_convergence_with_mode_count(basis):
    """Errors of modes 1-2 fall monotonically as the shaft mode count grows, from above (Rayleigh-Ritz) to the
    round-off of the eigenproblem (the Legendre basis at m = 12 is 1e-11 from the exact root, of either sign
    with the machine's BLAS: 1e-10 is the floor both checks allow)."""
    exact = cantilever_tip_body_xi(1.0, 0.0, 2)
    errs = np.array([tip_body_xi(SHAFT, 1.0, 0.0, basis=basis, modes=m, count=2) / exact - 1 for m in (3, 6, 12)])
    assert np.all(errs >= -1e-10)
    assert np.all(np.diff(errs, axis=0) <= 1e-10)
    assert errs[-1].max() < (2e-4 if basis == "paper" else 1e-9)


def test_paper_table2_rows_are_shifted():
    """The printed first rows belong to smaller mass ratios (see docs/paper-notes.md)."""
    assert paper_values.TABLE2[0.10][0] == pytest.approx(cantilever_tip_body_xi(0.0, 0.0, 1)[0], rel=1e-4)
    assert paper_values.TABLE2[0.25][0] == pytest.approx(cantilever_tip_body_xi(0.1, 0.0, 1)[0], rel=1e-4)
    assert paper_values.TABLE2[0.50][1] == pytest.approx(cantilever_tip_body_xi(0.25, 0.0, 2)[1], rel=1e-4)


def _massless_shaft_whirl(a, b, bp, s, sign):
    """Rigid disk (M = a rho A l, J_D = b rho A l^3, J_p = bp rho A l^3) on a massless cantilever:
    circular whirl xi (sign +1 forward, -1 backward) from the tip stiffness (EI/l^3) [[12, -6], [-6, 4]]:
    (12 - a xi^2)(4 - b xi^2 + sign bp s xi) - 36 = 0, a quartic in xi; positive roots ascending."""
    poly = np.polymul([-a, 0.0, 12.0], [-b, sign * bp * s, 4.0])
    poly[-1] -= 36.0
    r = np.roots(poly)
    return np.sort(r[(abs(r.imag) < 1e-9) & (r.real > 0)].real)


@pytest.mark.parametrize("s", [0.0, 0.02, 0.1, 0.5])
def test_spinning_exact_reference_tends_to_the_massless_shaft_closed_form(s):
    """Fig. 7's reference: with a shaft 1e4 times lighter than the disk the exact frequency equation
    must give the 4-DOF rigid-disk-on-massless-cantilever whirl, forward and backward."""
    from solvers.beam_exact import spinning_tip_disk_xi

    a, b, bp = 1e4, 1e4, 2e4
    for sign, fam in ((1.0, "forward"), (-1.0, "backward")):
        np.testing.assert_allclose(spinning_tip_disk_xi(a, b, bp, s, fam, 2), _massless_shaft_whirl(a, b, bp, s, sign),
                                   rtol=2e-4)


def test_fig7_model_against_the_exact_spinning_cantilever():
    """The assembled gyroscopic model of the spinning tip-disk cantilever (Fig. 7 case) against the
    exact frequency equation: the Legendre basis to 1e-8, the paper's basis within 7 % (it cannot carry
    the tip moment), and the Campbell branches keep their names: the second forward branch follows the
    disk's nutation, xi -> (J_p / J_D) s."""
    from solvers.beam_exact import spinning_tip_disk_xi
    from solvers.cantilever import tip_disk_campbell

    a, b, bp = 15.0, 25.0, 50.0
    spins = np.linspace(0.0, 3.0, 13)
    for basis, modes, tol in (("legendre", 12, 1e-8), ("paper", 6, 0.07)):
        c = tip_disk_campbell(SHAFT, a, b, bp, spins, basis=basis, modes=modes)
        for fam in ("forward", "backward"):
            for mode in (1, 2):
                sel = (c["family"] == fam) & (c["mode"] == mode)
                exact = [spinning_tip_disk_xi(a, b, bp, s, fam, 2)[mode - 1] for s in spins]
                np.testing.assert_allclose(c["frequency"][sel], exact, rtol=tol, err_msg=f"{basis} {fam} {mode}")
    fw2 = c["frequency"][(c["family"] == "forward") & (c["mode"] == 2)]
    assert fw2[-1] == pytest.approx(bp / b * 3.0, rel=0.01)
