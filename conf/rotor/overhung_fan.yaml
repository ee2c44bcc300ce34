# @package _global_
# A rotor that is not the paper's (issue 18): a stepped hollow steel shaft, free at both ends, on two
# bearings (conf/bearing/overhung_fan.yaml), with a turbine and a compressor disk between them and a
# bladed fan stage overhung beyond the front bearing. Every value is stated here (SI): the rotor is a
# made-up but plausible small turbofan core, not a published one, so that its numbers are checked
# against the independent finite-element model of the tests (tests/fe_rotor.py), not against a paper.
#   python -m pipeline rotor=overhung_fan stage=modal
#   python -m pipeline -m rotor=sinha_fan,overhung_fan stage=modal
defaults:
  - override /bearing: overhung_fan   # this rotor's own bearing stations (bearing=... still overrides)

rotor:
  name: overhung_fan
  speed_rpm: 5000.0            # operating speed [rpm] (tip speed 419 m/s)
  root: free                   # z = 0 is the shaft's free aft end
  shaft:
    sections:                  # end to end from z = 0 [m]; steel (E 210 GPa, 7850 kg/m^3)
      aft:  {start: 0.0,  end: 0.35, outer_radius: 0.045, inner_radius: 0.025, density: 7850.0, youngs_modulus: 210.0e9}
      core: {start: 0.35, end: 1.25, outer_radius: 0.065, inner_radius: 0.045, density: 7850.0, youngs_modulus: 210.0e9}
      fan:  {start: 1.25, end: 1.9,  outer_radius: 0.055, inner_radius: 0.035, density: 7850.0, youngs_modulus: 210.0e9}
    internal_damping_ratio: 0.0
    axial_load: 0.0
    torque: 0.0
  disks:                       # rigid disks without blades [m, kg, kg m^2]
    turbine:    {position: 0.2, mass: 60.0, diametral_inertia: 0.9, polar_inertia: 1.6, axial_offset: 0.0}
    compressor: {position: 0.8, mass: 35.0, diametral_inertia: 0.4, polar_inertia: 0.7, axial_offset: 0.0}
  disk:                        # the bladed fan disk, at the shaft's front end
    position: 1.9              # z [m]
    mass: 40.0                 # [kg]
    axial_length: 0.15         # [m]
    outer_radius: 0.3          # blade root radius [m]
    diametral_inertia: 0.975   # [kg m^2] solid disk M (3 r^2 + D_L^2) / 12
    polar_inertia: 1.8         # [kg m^2] solid disk M r^2 / 2
  blades:
    count: 22
    mass: 3.0                  # [kg] each
    area: 2.5e-3               # [m^2]
    second_moment: 1.5e-7      # [m^4]
    youngs_modulus: 110.0e9    # [Pa] titanium
    length: 0.5                # [m]
    tip_radius: 0.8            # [m] = disk.outer_radius + length
    stagger_deg: 55.0
    damping_ratio: 0.0
    chord: 0.25                # [m]
  unbalance:
    moment: 1.65               # [kg m]: one blade (3 kg) at r + L/2
    phase_deg: 0.0
    axial_offset: 0.075        # [m] D_L / 2

model:                         # a stepped shaft with disks inside the span: the spline basis carries the jumps of
  shaft_basis: spline          # W'' at its steps and disks (legendre at m = 12 is off by 1-3 %; spline at m = 32
  shaft_modes: 32              # agrees with tests/fe_rotor.py to 1e-8), reduced to its modes below 3 kHz with the
  shaft_cutoff_hz: 3000.0      # static shapes (its short spans' modes reach 190 kHz: the transient's step, rounding)

modal:                         # this rotor's speed range and stations (the command line still overrides)
  campbell_max_rpm: 8000.0
  unbalance_max_rpm: 8000.0
  unbalance_station: b2        # the front (fan) bearing
  fit_free: [b1, b2]
