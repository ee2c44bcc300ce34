"""The 360 deg rub of the stability analysis, linearised from the tips' contact (solvers/full_rub.py):
Eqs. 20-21 and Fig. 3 to first order, the preload's tilt and case-curvature terms in closed form, time
invariance in multi-blade coordinates, and the transient kernel's own Jacobian."""

from __future__ import annotations

import numpy as np
import pytest

from solvers import full_rub, stability, xy
from solvers.bases import ShaftBasis
from solvers.multiblade import transform
from solvers.system import assemble_shaft_disk

K_RUB, MU = 1e7, 0.01


def _rigid(rotor, m=4):
    return assemble_shaft_disk(rotor, ShaftBasis("paper", rotor.shaft.length, m))


def _disk_operators(model):
    basis = model.basis
    w, dw = basis.evaluate(basis.length, 0)[:, 0], basis.evaluate(basis.length, 1)[:, 0]
    return w, dw


def test_first_order_rub_is_eqs_20_21_with_the_sign_of_fig_3(rotor):
    """Without preload, on rigid blades: K_rub on the disk centre in both planes and the friction's
    F_x = mu K_rub v, F_y = -mu K_rub u (Fig. 3's caption), i.e. the stiffness K_rub (W W^T) in each
    plane plus -mu K_rub W W^T from v into the x equation and +mu K_rub W W^T from u into y."""
    base = _rigid(rotor)
    add = stability.with_full_rub(base, K_RUB, MU).stiffness - base.stiffness
    w, _ = _disk_operators(base)
    ww = K_RUB * np.outer(w, w)
    ux, vy = slice(0, None, 2), slice(1, None, 2)  # U_k, V_k interleaved
    np.testing.assert_allclose(add[ux, ux], ww, rtol=1e-6, atol=1e-6 * K_RUB)
    np.testing.assert_allclose(add[vy, vy], ww, rtol=1e-6, atol=1e-6 * K_RUB)
    # stiffness K f = -F: F_x = +mu K v means K[x, v] = -mu K_rub
    np.testing.assert_allclose(add[ux, vy], -MU * ww, rtol=1e-6, atol=1e-6 * MU * K_RUB)
    np.testing.assert_allclose(add[vy, ux], MU * ww, rtol=1e-6, atol=1e-6 * MU * K_RUB)
    assert np.allclose(add, stability.with_full_rub(base, K_RUB, MU, complete=False).stiffness - base.stiffness,
                       rtol=1e-9, atol=1e-9 * K_RUB)


def test_the_preload_softens_the_tilt_and_the_case_curvature_stiffens_the_centre(rotor):
    """With the complete tip position and a preload F_0 on each of N tips (no friction, rigid blades): the
    tilt's -1/2 R s_r^2 in the reach gives -F_0 R N/2 on each slope (the R u_z^2 of Eqs. 20-21) and the
    case's curvature (c_t)^2 / 2R gives F_0 N / (2R) on the centre, on top of K_rub; the paper's gap has
    neither."""
    base = _rigid(rotor)
    count, radius, f0 = rotor.blades.count, rotor.blades.tip_radius, 500.0
    add = stability.with_full_rub(base, K_RUB, 0.0, f0).stiffness - base.stiffness
    paper = stability.with_full_rub(base, K_RUB, 0.0, f0, complete=False).stiffness - base.stiffness
    w, dw = _disk_operators(base)
    plane = (K_RUB + f0 * count / (2 * radius)) * np.outer(w, w) - f0 * radius * count / 2 * np.outer(dw, dw)
    scale = K_RUB * np.abs(w).max() ** 2
    np.testing.assert_allclose(add, xy.both_planes(plane), atol=1e-9 * scale)
    np.testing.assert_allclose(paper, xy.both_planes(K_RUB * np.outer(w, w)), atol=1e-9 * scale)


def test_the_rub_in_multi_blade_coordinates_does_not_depend_on_the_rotor_angle(paper_rotor):
    """T(theta)^T K(theta) T(theta) of the flexible blades' rub (friction, preload, complete position) is
    the same at every rotor angle: the multi-blade equations stay time-invariant."""
    from solvers.bases import BladeBasis
    from solvers.system import assemble_bladed_rotor

    br = assemble_bladed_rotor(paper_rotor, ShaftBasis("paper", paper_rotor.shaft.length, 3),
                               BladeBasis("geometric", 1.0, 2))
    rub = full_rub.RubContact(K_RUB, MU, 700.0, True)
    ix = br.index

    def mbc(theta):
        t = transform(ix.shaft, ix.per_blade, ix.count, theta)
        return t.T @ full_rub.fixed_frame_stiffness(br.tips, rub, br.ops.centre, br.ops.slope, ix.size, theta) @ t

    k0 = mbc(0.0)
    for theta in (0.37, 1.9, 4.0):
        np.testing.assert_allclose(mbc(theta), k0, atol=1e-9 * np.abs(k0).max())


@pytest.mark.parametrize("tip", ["complete", "paper"])
def test_the_linear_rub_is_the_transient_kernels_own_linearisation(tip):
    """The kernel's Jacobian (central differences of its compiled right-hand side) with every tip pressing
    the 360 deg rub's lining (rub=full_360: K_rub = 10 MN/m, 1 mm interference, mu = 0.01), less the same
    without the lining, is -M(theta)^-1 K_rub(theta) of ``full_rub`` at the same rotor angle, with the
    preload 2 K_rub / N * 1 mm: the stability stage's rub is the transient's contact, linearised."""
    from pipeline.build import transient_setup_from
    from solvers.transient.build import fresh, new_state
    from solvers.transient.stepping import jacobian
    from tests.conftest import compose_config

    common = ["+experiment=full_rub", "model.shaft_modes=4", "model.blade_modes=2", f"rub.tip_position={tip}",
              "rub.friction_static=0.01"]
    theta = 0.3

    def jac(extra):
        setup = transient_setup_from(compose_config(common + extra))
        kernel = fresh(setup.model)
        y = np.zeros(2 * setup.model.size + 2)
        y[-2], y[-1] = theta, 100 * np.pi
        return setup, jacobian(kernel, new_state(kernel), y)

    setup, pressed = jac([])
    _, free = jac(["rub=air_gap"])
    n, br, case = setup.model.size, setup.bladed, setup.case
    preload = 2 * case.filler_stiffness / br.index.count * -case.filler_gap
    rub = full_rub.RubContact(case.filler_stiffness, case.friction_dynamic, preload, tip == "complete")
    k = full_rub.fixed_frame_stiffness(br.tips, rub, br.ops.centre, br.ops.slope, br.index.size, theta)
    ref = -np.linalg.solve(br.parts(theta).mass, k)
    np.testing.assert_allclose((pressed - free)[n:, :n], ref, atol=1e-6 * np.abs(ref).max())
