"""The display geometry (solvers.geometry): the cached basis a replay evaluates once per job gives the
basis's own values at every set of points and derivative it is asked for, and the geometry built on it
is the same as on the basis itself."""

from __future__ import annotations

import numpy as np

from pipeline.build import blade_basis_for
from solvers import geometry


def test_a_cached_basis_gives_the_basis_values_for_each_set_of_points(rotor, disc):
    basis = disc.shaft_basis_for(rotor)
    cached = geometry.CachedBasis(basis)
    z = np.linspace(0.0, rotor.shaft.length, 40)
    for points, derivative in ((z, 0), (z, 1), (z[:7], 0), (rotor.disk_position, 0), (rotor.disk_position, 1)):
        first = cached.evaluate(points, derivative)
        np.testing.assert_array_equal(first, basis.evaluate(points, derivative))
        assert cached.evaluate(points, derivative) is first, "computed once"
    assert cached.length == basis.length
    coords = np.random.default_rng(1).normal(scale=1e-3, size=2 * cached.evaluate(z, 0).shape[0])
    np.testing.assert_array_equal(geometry.shaft_line(cached, coords, z, 10.0),
                                  geometry.shaft_line(basis, coords, z, 10.0))
    centre, slope = geometry.disk_state(cached, coords, rotor.disk_position)
    blades = blade_basis_for(disc, rotor)
    x = np.random.default_rng(2).normal(scale=1e-2, size=(rotor.blades.count, blades.evaluate(0.5, 0).shape[0]))
    np.testing.assert_array_equal(geometry.blade_lines(rotor, geometry.CachedBasis(blades), centre, slope, x, 0.3),
                                  geometry.blade_lines(rotor, blades, centre, slope, x, 0.3))
