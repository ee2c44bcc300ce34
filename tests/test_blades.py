"""The flexible blade (Table 4) against closed forms and the Chebyshev reference."""

import numpy as np
import pytest

from solvers import beam_reference as ref
from solvers.bases import BladeBasis
from solvers.beam_exact import cantilever_tip_body_xi
from solvers.blades import blade_forms, clamped_blade_frequencies, critical_tip_loads, critical_tip_loads_tipload_basis

SPEED = 100 * np.pi  # 3000 rpm


@pytest.fixture(scope="module")
def blade(rotor):
    return rotor.blades


def _scale(b):
    return np.sqrt(b.bending_stiffness / b.mass_per_length) / b.length**2


def test_stationary_blade_within_tenth_of_percent(blade, disc):
    """Default n: xi of modes 1-3 within 0.1 % of the clamped-free beam (3.5160, 22.034, 61.697)."""
    forms = blade_forms(blade, BladeBasis("geometric", blade.length, disc.blade_modes))
    xi = clamped_blade_frequencies(forms, 0.0)[:3] / _scale(blade)
    np.testing.assert_array_less(np.abs(xi / cantilever_tip_body_xi(0, 0, 3) - 1), 1e-3)


def _euler_loads(blade, count):
    return np.array([((2 * k - 1) * np.pi / (2 * blade.length)) ** 2 * blade.bending_stiffness
                     for k in range(1, count + 1)])


def test_stationary_buckling_loads_tip_load_basis(blade, disc):
    """Eq. (13) in full (a_1n, a_2n from the tip shear condition at F_a): modes 1-3 within 0.5 %
    of (2k-1)^2 pi^2 EI / (4 L^2) at the default n."""
    p = critical_tip_loads_tipload_basis(blade, disc.blade_modes, 0.0)[:3]
    np.testing.assert_array_less(np.abs(p / _euler_loads(blade, 3) - 1), 5e-3)
    assert p[0] == pytest.approx(_euler_loads(blade, 1)[0], rel=2e-5)


def test_stationary_buckling_loads_geometric_basis_converge(blade):
    """The geometric form does not satisfy the tip shear condition and converges from above, slower."""
    errs = [critical_tip_loads(blade_forms(blade, BladeBasis("geometric", blade.length, n)), 0.0)[:3]
            / _euler_loads(blade, 3) - 1 for n in (4, 6, 10)]
    assert np.all(np.diff(np.array(errs), axis=0) < 0) and np.all(np.array(errs) > 0)
    np.testing.assert_array_less(errs[-1], 5e-3)


def test_chebyshev_reference_against_closed_forms(blade):
    beam = ref.RotatingBeam.of(blade)
    w = ref.rotating_cantilever_frequencies(beam, 0.0, count=4) / _scale(blade)
    np.testing.assert_allclose(w, cantilever_tip_body_xi(0, 0, 4), rtol=1e-6)
    p = ref.critical_compressive_loads(beam, 0.0, count=3)
    exact = np.array([((2 * k - 1) * np.pi / 2) ** 2 for k in (1, 2, 3)]) * blade.bending_stiffness / blade.length**2
    np.testing.assert_allclose(p, exact, rtol=1e-6)


def test_chebyshev_reference_is_converged(blade):
    beam = ref.RotatingBeam.of(blade)
    np.testing.assert_allclose(ref.rotating_cantilever_frequencies(beam, SPEED, n=28, count=4),
                               ref.rotating_cantilever_frequencies(beam, SPEED, n=40, count=4), rtol=1e-6)


@pytest.mark.parametrize("softening", [False, True])
def test_rotating_blade_within_one_percent_of_reference(blade, disc, softening):
    forms = blade_forms(blade, BladeBasis("geometric", blade.length, disc.blade_modes))
    ours = clamped_blade_frequencies(forms, SPEED, spin_softening=softening)[:3]
    kappa = np.cos(blade.stagger) ** 2 if softening else 0.0
    theirs = ref.rotating_cantilever_frequencies(ref.RotatingBeam.of(blade), SPEED, kappa=kappa, count=3)
    np.testing.assert_array_less(np.abs(ours / theirs - 1), 1e-2)


def test_rotating_buckling_within_one_percent(blade):
    forms = blade_forms(blade, BladeBasis("geometric", blade.length, 6))
    ours = critical_tip_loads(forms, SPEED)[:2]
    theirs = ref.critical_compressive_loads(ref.RotatingBeam.of(blade), SPEED, count=2)
    np.testing.assert_array_less(np.abs(ours / theirs - 1), 1e-2)


def test_southwell_form_for_the_first_mode(blade):
    """omega^2 = omega_0^2 + phi Omega^2 with phi from the 3000 rpm point reproduces omega within
    0.5 % from rest to 3000 rpm; phi ~ 1.95 (handbook: 1.17 + 1.56 r/L for r/L = 0.5)."""
    beam = ref.RotatingBeam.of(blade)
    w0 = ref.rotating_cantilever_frequencies(beam, 0.0, count=1)[0]
    phi = (ref.rotating_cantilever_frequencies(beam, SPEED, count=1)[0] ** 2 - w0**2) / SPEED**2
    assert 1.93 < phi < 1.98
    forms = blade_forms(blade, BladeBasis("geometric", blade.length, 4))
    ours0 = clamped_blade_frequencies(forms, 0.0)[0]
    ours_phi = (clamped_blade_frequencies(forms, SPEED)[0] ** 2 - ours0**2) / SPEED**2
    assert ours_phi == pytest.approx(phi, rel=2e-3)
    for speed in (50.0, 150.0, 250.0):
        w = ref.rotating_cantilever_frequencies(beam, speed, count=1)[0]
        assert np.sqrt(w0**2 + phi * speed**2) == pytest.approx(w, rel=5e-3)


def test_paper_table4_rotating_values_are_flapwise(blade):
    """The paper's 3000 rpm xi_1 = 6.7116 is within 0.3 % of the tension-only model and 5 % above
    the model with spin softening."""
    beam = ref.RotatingBeam.of(blade)
    flap = ref.rotating_cantilever_frequencies(beam, SPEED, count=1)[0] / _scale(blade)
    inplane = ref.rotating_cantilever_frequencies(beam, SPEED, kappa=np.cos(blade.stagger) ** 2, count=1)[0] \
        / _scale(blade)
    assert 6.7116 == pytest.approx(flap, rel=3e-3)
    assert 6.7116 / inplane - 1 > 0.04


def test_blade_damping_ratio_follows_eq2(blade):
    """C = 2 zeta_b C_c int Y''Y'' (Eq. 2 as a distributed Kelvin-Voigt damping, C_c = L^2/pi^2 sqrt(EI rhoA)):
    modal damping ratio of mode k is zeta_b xi_k / pi^2."""
    from dataclasses import replace

    from solvers.state_space import state_matrix

    damped = replace(blade, damping_ratio=0.02)
    forms = blade_forms(damped, BladeBasis("geometric", blade.length, 6))
    lam = np.linalg.eigvals(state_matrix(forms.mass, forms.damping, forms.bending))
    lam = lam[lam.imag > 0]
    lam = lam[np.argsort(lam.imag)][:2]
    zeta = -lam.real / np.abs(lam)
    xi = np.abs(lam) / _scale(blade)
    np.testing.assert_allclose(zeta, 0.02 * xi / np.pi**2, rtol=1e-9)
