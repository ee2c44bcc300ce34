"""The blade's Ritz basis (``solvers.reduction.reduced_blade_basis``: modes below a cut-off plus static shapes)
against closed forms of the clamped-free beam and against the functions it is made of."""

import numpy as np
import pytest

from solvers.bases import BladeBasis
from solvers.blades import blade_forms, clamped_blade_frequencies, clamped_blade_stiffness
from solvers.reduction import reduced_blade_basis, ritz_vectors

FUNCTIONS, CUTOFF = 20, 2000.0


@pytest.fixture(scope="module")
def blade(rotor):
    return rotor.blades


def _compliance(forms, load, speed=0.0, softening=False):
    """Y(L)^T K^-1 load: the tip's static deflection [m] under the generalized ``load``."""
    return forms.tip @ np.linalg.solve(clamped_blade_stiffness(forms, speed, 0.0, softening), load)


def _reduced(blade, speed=0.0, softening=False, cutoff=CUTOFF):
    return reduced_blade_basis(blade, BladeBasis("geometric", blade.length, FUNCTIONS, blade.bending_stiffness),
                               cutoff, speed, softening)


def test_tip_and_uniform_load_deflections_are_the_cantilevers(blade):
    """A blade reduced at rest keeps the static shapes of a tip force and of a uniform load: its tip moves by
    L^3 / (3 EI) per N at the tip and by rho A L^4 / (8 EI) under its own weight per g of acceleration along
    its normal, the clamped-free beam's closed forms, as closely as its 20 functions do (2e-5 and 1e-7: the
    functions, with Y''(L) = 0, carry the tip shear's cubic only slowly, -1.0e-5 at n = 20) and to 1e-9 of them;
    6 coordinates (4 modes)."""
    ell, ei, rho_a = blade.length, blade.bending_stiffness, blade.mass_per_length
    basis = _reduced(blade)
    forms = blade_forms(blade, basis)
    full = blade_forms(blade, basis.parent)
    assert basis.size == 6
    assert _compliance(forms, forms.tip) == pytest.approx(ell**3 / (3.0 * ei), rel=2e-5)
    assert _compliance(forms, forms.first_moment) == pytest.approx(rho_a * ell**4 / (8.0 * ei), rel=1e-7)
    assert _compliance(forms, forms.tip) == pytest.approx(_compliance(full, full.tip), rel=1e-9)
    assert _compliance(forms, forms.first_moment) == pytest.approx(_compliance(full, full.first_moment), rel=1e-9)


def test_the_modes_alone_miss_the_tip_compliance(blade):
    """The same modes without the static shapes are too stiff at the tip (the test above can fail)."""
    parent = BladeBasis("geometric", blade.length, FUNCTIONS, blade.bending_stiffness)
    full = blade_forms(blade, parent)
    k = clamped_blade_stiffness(full, 0.0)
    modes = ritz_vectors(full.mass, k, CUTOFF, np.zeros((FUNCTIONS, 0)))
    tip = modes.T @ full.tip
    reduced = tip @ np.linalg.solve(modes.T @ k @ modes, tip)
    assert reduced < (1.0 - 1e-4) * blade.length**3 / (3.0 * blade.bending_stiffness)


@pytest.mark.parametrize("softening", [False, True])
def test_modes_below_the_cutoff_are_the_functions_modes(rotor, blade, softening):
    """At the speed it was made for, the reduced blade's frequencies below the cut-off are those of its 20
    functions (1e-9); at rest, where the Ritz vectors are not the modes, within 2e-4 (Table 4's columns)."""
    parent = BladeBasis("geometric", blade.length, FUNCTIONS, blade.bending_stiffness)
    full, reduced = blade_forms(blade, parent), blade_forms(blade, _reduced(blade, rotor.speed, softening))
    at_speed = clamped_blade_frequencies(full, rotor.speed, 0.0, softening)
    kept = int(np.sum(at_speed < 2.0 * np.pi * CUTOFF))
    assert kept == 4
    np.testing.assert_allclose(clamped_blade_frequencies(reduced, rotor.speed, 0.0, softening)[:kept],
                               at_speed[:kept], rtol=1e-9)
    at_rest = clamped_blade_frequencies(full, 0.0, 0.0, softening)[:kept]
    np.testing.assert_allclose(clamped_blade_frequencies(reduced, 0.0, 0.0, softening)[:kept], at_rest, rtol=2e-4)


def test_static_tip_deflection_at_speed_is_the_functions(rotor, blade):
    """Spinning, the tip's static flexibility (centrifugally stiffened, softened in plane) is that of the 20
    functions, exactly (1e-9): the static shape is the one at the operating speed."""
    parent = BladeBasis("geometric", blade.length, FUNCTIONS, blade.bending_stiffness)
    full, reduced = blade_forms(blade, parent), blade_forms(blade, _reduced(blade, rotor.speed, True))
    assert _compliance(reduced, reduced.tip, rotor.speed, True) == pytest.approx(
        _compliance(full, full.tip, rotor.speed, True), rel=1e-9)
