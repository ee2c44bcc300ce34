"""Shape functions: boundary values and derivatives against finite differences."""

import numpy as np
import pytest

from solvers.bases import Quadrature, ShaftBasis


@pytest.mark.parametrize("kind", ["paper", "legendre"])
@pytest.mark.parametrize("slope", ["clamped", "free"])
def test_derivatives_match_finite_differences(kind, slope):
    b = ShaftBasis(kind, 3.5, 6, root_slope=slope)
    z = np.linspace(0.2, 3.3, 7)
    h = 1e-5
    for d in range(4):
        fd = (b.evaluate(z + h, d) - b.evaluate(z - h, d)) / (2 * h)
        np.testing.assert_allclose(fd, b.evaluate(z, d + 1), rtol=1e-6, atol=1e-6)


@pytest.mark.parametrize("kind", ["paper", "legendre"])
def test_flexible_functions_are_clamped_at_the_root(kind):
    b = ShaftBasis(kind, 3.5, 8, include_translation=False)
    np.testing.assert_allclose(b.evaluate(0.0, 0), 0.0, atol=1e-14)
    np.testing.assert_allclose(b.evaluate(0.0, 1), 0.0, atol=1e-14)


def test_paper_basis_carries_no_tip_moment():
    """Every W_m = 1 - cos(alpha_m z) has W_m''(l) = 0 (why Table 3 converges slowly)."""
    b = ShaftBasis("paper", 3.5, 10, include_translation=False)
    np.testing.assert_allclose(b.evaluate(3.5, 2), 0.0, atol=1e-12)
    leg = ShaftBasis("legendre", 3.5, 10, include_translation=False)
    assert np.abs(leg.evaluate(3.5, 2)).max() > 0.01


def test_paper_basis_first_function():
    b = ShaftBasis("paper", 2.0, 1)
    z = np.array([0.0, 1.0, 2.0])
    np.testing.assert_allclose(b.evaluate(z)[1], 1 - np.cos(np.pi / 4 * z))
    np.testing.assert_allclose(b.evaluate(z)[0], 1.0)
    assert b.labels == ["0", "1"]


def test_quadrature_is_exact_for_the_products():
    q = Quadrature.gauss(0.0, 2.0, 40)
    f = np.array([np.cos(q.nodes * 7.3)])
    got = q.integrate(f, f)[0, 0]
    exact = 1.0 + np.sin(2 * 7.3 * 2.0) / (4 * 7.3)
    assert got == pytest.approx(exact, rel=1e-13)


def test_bad_basis_arguments():
    with pytest.raises(ValueError, match="unknown"):
        ShaftBasis("chebyshev", 1.0, 3)
    with pytest.raises(ValueError, match=">= 1"):
        ShaftBasis("paper", 1.0, 0)
