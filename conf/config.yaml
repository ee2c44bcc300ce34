# tiprub main config: compose a rotor, its bearings and a rub scenario, then run stages.
defaults:
  - rotor: sinha_fan
  - bearing: rolling_element
  - rub: air_gap
  - _self_

stage: modal          # which stage(s) to run: modal (a name or a list of names)
clearance: 5.0        # radial blade-tip clearance to the rigid case [cm]
fit_bearings: false   # stage=modal: refit the free bearing stiffnesses to the paper's system modes

model:
  shaft_modes: 6              # m: flexible shaft functions W_1..W_m (Eqs. 26-27), >= 1
  blade_modes: 4              # n: blade functions Y_1..Y_n per blade (Eq. 13), >= 1 (4: modes 1-3 within 0.1 %)
  blades: flexible            # flexible (N blades with their own coordinates) | rigid (lumped into the disk)
  blade_basis: geometric      # geometric (Eq. 13, a_1n = 0) | tip_load (Eq. 13 with the F_a-dependent a_1n, a_2n)
  blade_angles: frozen        # frozen (blade angles at t = 0 in eigen-analysis, as the paper) | coleman (exact, N >= 3)
  spin_softening: false       # -rho A Omega^2 cos^2(beta) eta^2 of the in-plane part (the paper leaves it out)
  shaft_basis: paper          # paper (1 - cos alpha_m z, Eqs. 26-27) | legendre (converges with a tip moment)
  root_slope: clamped         # clamped (the paper's basis: W'(0) = 0) | free (adds the rigid tilt W = z/l)
  shaft_rotary_inertia: true  # shaft I_d, I_p terms (Rayleigh beam); false = Euler-Bernoulli shaft

modal:
  table2_mass_ratios: [0.0, 0.1, 0.25, 0.5, 0.75, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 15.0, 35.0]
  table3_mass_ratio: 15.0     # M_D / M_s of Table 3 [-]
  table3_inertia_ratios: [0.0, 0.025, 0.05, 0.5, 2.5, 5.0, 10.0, 25.0, 50.0]  # J_D / (rho A l^3)_s [-]
  convergence_mode_counts: [2, 4, 6, 8, 12, 16, 24]   # shaft mode counts for the convergence tables
  campbell_max_rpm: 3000.0    # top of the Campbell diagram [rpm]
  campbell_points: 61         # speeds in the Campbell diagram
  campbell_modes: 2           # forward and backward modes shown
  unbalance_max_rpm: 3000.0   # top of the unbalance-response sweep [rpm]
  unbalance_points: 601       # speeds in the unbalance response
  unbalance_station: b3       # bearing whose (u, v) response is tabulated (Fig. 6: bearing 3)
  mode_shape_count: 4         # system mode shapes logged to the recording
  table4_speed_rpm: 3000.0    # rotating column of Table 4 [rpm]
  reference_points: 32        # Chebyshev collocation points of the independent blade reference
  min_shaft_share: 0.5        # a mode is 'shaft bending' when the shaft carries this share of its kinetic energy
  campbell_max_hz: 150.0      # modes below this frequency go in campbell_all [Hz]
  fit_targets_hz: [14.86, 44.49]  # the paper's two system modes [Hz]
  fit_free: [b2, b3]          # bearings whose (isotropic) stiffness the fit may change

hydra:
  job:
    name: tiprub
    chdir: false
  run:
    dir: outputs/runs/${now:%Y-%m-%d_%H-%M-%S}
  sweep:
    dir: outputs/sweeps/${now:%Y-%m-%d_%H-%M-%S}
    subdir: ${hydra.job.num}_${hydra.job.override_dirname}
