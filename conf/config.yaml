# tiprub main config: compose a rotor, its bearings and a rub scenario, then run stages.
defaults:
  - _self_                    # first: a group option (a rotor file that also sets modal.*) overrides this file
  - bearing: damped           # before rotor: a rotor file may choose its own bearings (override /bearing: ...)
  - rotor: sinha_fan          # conf/rotor/: sinha_fan (the paper's) | overhung_fan (a stepped shaft, three disks)
  - rub: air_gap              # the case and its lining, contact and friction laws (conf/rub/)
  - speed: torque_balance     # the spin-speed law of the transient (conf/speed/)
  - integrator: rk43          # the transient's integrator, its step (ceiling) and tolerances (conf/integrator/)
  - override hydra/help: tiprub  # python -m pipeline --help (conf/hydra/help/tiprub.yaml)
  - override hydra/launcher: fork  # sweeps: a job per core, each a fork of the sweep's process
                                   # (hydra_plugins/tiprub_launcher; basic | joblib | cluster: README)

stage: [modal, transient]  # stage(s) to run: modal, stability, transient (a name or a list of names)
clearance: 5.0        # radial blade-tip clearance to the rigid case [cm]
fit_bearings: false   # stage=modal: refit the free bearing stiffnesses to the paper's system modes
sweep_dir: null       # stage=stiffness: the sweep directory to aggregate (Figs. 13-15)
resume: false         # skip a job whose outputs are complete for the same config hash (rerun a sweep with
                      # the same hydra.sweep.dir=... to finish only the missing or failed jobs)
debug:
  fault: none         # fault injection for the fault-tolerance tests: none | sigterm | sigkill | raise
  fault_at: 0.5       # ... at this fraction of the transient's duration
  fault_job: null     # ... only in the sweep job with this number (null: every job)
  skip_step_check: false  # run a fixed integrator.step beyond the stability limit (to see it blow up: the job
                          # fails as numerically unstable)

model:                        # the converged, physically complete model; +experiment=paper: the paper's choices
  shaft_modes: 12             # m: flexible shaft functions W_1..W_m (Eqs. 26-27), >= 1 (paper: 6)
  blade_modes: 20             # n: blade functions Y_1..Y_n per blade (Eq. 13), 1..20 (4: modes 1-3 within 0.1 %;
                              # paper: 4), reduced below blade_cutoff_hz
  blades: flexible            # flexible (N blades with their own coordinates) | rigid (lumped into the disk)
  blade_basis: geometric      # geometric (Eq. 13, a_1n = 0) | tip_load (Eq. 13 with the F_a-dependent a_1n, a_2n: the
                              # critical tip loads of Table 4; at F_a = 0, as the transient builds it, the two are equal)
  blade_angles: coleman       # coleman (exact, multi-blade coordinates, N >= 3) | frozen (the paper's: the blade
                              # angles at t = 0 in eigen-analysis; a spurious negative stiffness at speed)
  spin_softening: true        # -rho A Omega^2 cos^2(beta) eta^2 of the in-plane part (the paper leaves it out: false)
  shaft_basis: legendre       # legendre (carries the overhung disk's tip moment) | paper (1 - cos alpha_m z, Eqs. 26-27)
  shaft_rotary_inertia: true  # shaft I_d, I_p terms (Rayleigh beam); false = Euler-Bernoulli shaft
  shaft_cutoff_hz: null       # reduce the shaft basis to its modes below this [Hz] plus the static shapes at the
                              # bearings and the disk (solvers.reduction; null: the basis as it is)
  blade_cutoff_hz: 3000.0     # reduce the blade basis to its modes below this [Hz] (clamped, at the operating speed)
                              # plus the static shapes of a tip force and the disk's inertial loads (null: as it is):
                              # 7 coordinates a blade whose 5 cm peaks are within 1 % of the 20 functions' (10 functions:
                              # 4 %), the highest at 5.9 kHz (the 20 functions': 47 kHz; docs/paper-notes.md)
  blade_model: modal          # the transient's blade: modal (blade_modes functions, linear with second-order
                              # shortening) | exact (geometrically exact, axially extensible: large rotations and
                              # stretch, the tip on the case exact; ~28x slower, see README)
  exact_bending_modes: 6      # exact blade: bending modes kept (+ the static shape of a tip shear), >= 1
  exact_axial_modes: 1        # exact blade: axial modes kept (+ the uniform strain of a tip thrust), >= 0
  exact_points: 12            # exact blade: Gauss points along the blade (its quadrature), >= 4

modal:
  table2_mass_ratios: [0.0, 0.1, 0.25, 0.5, 0.75, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 15.0, 35.0]
  table3_mass_ratio: 15.0     # M_D / M_s of Table 3 [-]
  table3_inertia_ratios: [0.0, 0.025, 0.05, 0.5, 2.5, 5.0, 10.0, 25.0, 50.0]  # J_D / (rho A l^3)_s [-]
  fig7_mass_ratio: 15.0       # Fig. 7, the spinning tip-disk cantilever: M_D / M_s [-]
  fig7_polar_ratio: 50.0      # ... J_p / (rho A l^3)_s [-] ("disk/shaft polar inertia = 50", Table 3's normalisation)
  fig7_inertia_ratio: 25.0    # ... J_D / (rho A l^3)_s [-] (not in the paper: a thin disk, J_D = J_p / 2)
  fig7_max_speed: 3.0         # ... top of the spin axis s = Omega l^2 sqrt(rho A / EI) [-]
  fig7_points: 31             # ... spins in the diagram
  convergence_mode_counts: [2, 4, 6, 8, 12, 16, 24]   # shaft mode counts for the convergence tables
  campbell_max_rpm: 3000.0    # top of the Campbell diagram [rpm]
  campbell_points: 61         # speeds in the Campbell diagram
  campbell_modes: 2           # forward and backward modes shown
  critical_max_rpm: auto      # top of the critical-speed search [rpm]; auto: beyond the Campbell diagram until the
                              # first campbell_modes forward and backward branches have crossed 1X (at most 4x the
                              # higher of campbell_max_rpm and the operating speed)
  unbalance_max_rpm: 3000.0   # top of the unbalance-response sweep [rpm]
  unbalance_points: 601       # grid points over 0..unbalance_max_rpm (the 0 rpm point, no unbalance force, left out)
  unbalance_station: b3       # bearing whose (u, v) response is tabulated (Fig. 6: bearing 3)
  mode_shape_count: 4         # system mode shapes logged to the recording
  table4_speed_rpm: 3000.0    # rotating column of Table 4 [rpm]
  reference_points: 32        # Chebyshev collocation points of the independent blade reference
  min_shaft_share: 0.5        # a mode is 'shaft bending' when the shaft carries this share of its kinetic energy
  campbell_max_hz: 150.0      # modes below this frequency go in campbell_all [Hz]
  fit_targets_hz: [14.86, 44.49]  # the paper's two system modes [Hz]
  fit_free: [b2, b3]          # bearings whose (isotropic) stiffness the fit may change

stability:
  blade_angles: coleman       # eigen-analysis of the map: coleman (exact) | frozen (the paper's; spurious negative
                              # stiffness at speed, see docs/paper-notes.md)
  parameter: internal_damping_ratio  # internal_damping_ratio | bearing_damping | torque | axial_load | friction | rub_stiffness
  parameter_values: [0.0, 0.002, 0.005, 0.01]  # values of the parameter (units: -, N s/m, N m, N, -, N/m)
  speed_rpm_min: 0.0          # speed axis of the map [rpm]
  speed_rpm_max: 4000.0
  speed_points: 41
  modes: 8                    # lowest modes tracked in the map and the root locus
  rub_stiffness: 1.0e7        # K_rub [N/m] of the 360 deg rub when parameter = friction
  rub_friction: 0.01          # mu of the 360 deg rub when parameter = rub_stiffness
  rub_interference: 1.0e-3    # the tips' interference with the 360 deg rub's lining [m] (as rub=full_360): a
                              # preload 2 K_rub / N times it on every tip; the tip position is rub.tip_position
  parametric:
    kind: axial_load          # axial_load (P_t) | torque (T_t) on the shaft, rigid blades | case_load (F_case on one blade)
    order: 2.0                # q of psi(t) = cos(q Omega t) for axial_load and torque
    case_modes: 4             # N_c of F_case = F_max cos(N_c Omega t)
    amplitudes: [2.0e5, 5.0e5]  # P_t [N], T_t [N m] or F_max [N]
    speed_rpm_min: 600.0
    speed_rpm_max: 4000.0
    speed_points: 69
    reduced_modes: 6          # undamped shaft modes kept (axial_load, torque)
    harmonics: 4              # least half-harmonics -H..H of the harmonic balance (Eq. 40)
    max_harmonics: 30         # at most this many (low speeds need more to cover the highest mode)
    floquet_checks: 3         # speeds checked by Floquet multipliers

transient:
  duration: 1.2               # simulated time after the blade loss [s]
  decimate: 10                # keep every k-th step in the outputs (error-controlled steps: a sample every k step
                              # ceilings, rounded down, landed on exactly)
  replay_frames: 600          # frames of the 3D replay in transient.rrd
  replay_magnification: 5.0   # the shaft's and disk's displacement x this in the replay's main view (true scale
                              # beside it; the blades' own deflections at true scale in both), 1..1000
  loss_time: 0.0              # blade-loss instant [s]
  loss_angle: 180.0           # fixed-frame angle of the lost blade's unbalance at the loss [deg] (Fig. 12: 9 o'clock)
  remove_blade: false         # true: remove the lost blade's mass and stiffness instead of adding m_r
  residual_unbalance: 0.1     # nominal unbalance before the loss [kg m] (steady state of Eq. 47 at the start)
  blade_loss: true            # false: no blade is lost; the rotor's unbalance (rotor.unbalance) acts from the start,
                              # a plain unbalance run-down (with rub=none: no case)
  divergence_limit: auto      # disk-centre radius [m] beyond which the run stops as diverged (auto: R / 3, 0.5 m here)
  bearing_failure: true       # a bearing whose load exceeds its capacity fails and is removed

hydra:
  callbacks:
    aggregate:
      _target_: pipeline.callbacks.AggregateSweep
  job:
    name: tiprub
    chdir: false
    config:
      override_dirname:
        exclude_keys: [resume, debug.fault, debug.fault_at, debug.fault_job]
  run:
    dir: outputs/runs/${now:%Y-%m-%d_%H-%M-%S}${tiprub.run_suffix:${hydra.job.override_dirname}}  # time, overrides
  sweep:
    dir: outputs/sweeps/${now:%Y-%m-%d_%H-%M-%S}
    subdir: ${hydra.job.num}_${tiprub.dirname:${hydra.job.override_dirname}}  # pipeline/dirnames.py: <= 120 chars
