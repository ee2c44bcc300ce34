# Sinha's fan rotor: Table 1 of the paper, in SI. Values the paper does not give are marked.
name: sinha_fan
speed_rpm: 3000.0             # steady operating speed [rpm] (Omega = 314.159 rad/s)
root: guided                  # z = 0: clamped (u = u' = 0) | pinned (u = 0) | guided (u' = 0: the paper's basis,
                              # the root's translation held by bearing b1) | free
shaft:
  length: 3.5                 # l [m] (350 cm)
  outer_radius: 0.070         # r_o [m] (7.0 cm)
  inner_radius: 0.055         # r_i [m] (5.5 cm)
  density: 7833.0             # rho_s [kg/m^3] (printed "7.833 g/cm", meant g/cm^3)
  youngs_modulus: 200.0e9     # E_s [Pa] (200 GPa)
  internal_damping_ratio: 0.0 # zeta [-] of H = l^2/pi^2 sqrt(EI rho A) (Eq. 19); not given
  axial_load: 0.0             # P_0 [N], tension positive (Eq. 24); not given
  torque: 0.0                 # T_0 [N m], positive = driving (Eq. 25); not given
disk:                         # the bladed disk, at the shaft's end (the paper's overhung disk; position: z [m] elsewhere)
  mass: 150.0                 # M_D [kg]
  axial_length: 0.25          # D_L [m] (25 cm)
  outer_radius: 0.5           # r [m] = blade root radius (50 cm)
  diametral_inertia: 10.156   # J_D [kg m^2]; not given: solid disk M_D (3 r^2 + D_L^2) / 12
  polar_inertia: 18.75        # J_pD [kg m^2]; not given: solid disk M_D r^2 / 2
  position: null              # z [m] of the bladed disk (null: the shaft's end, z = l)
disks: {}                     # other rigid disks: name: {position [m], mass [kg], diametral_inertia, polar_inertia
                              # [kg m^2], axial_offset [m]} (none on the paper's rotor)
blades:
  count: 28                   # N [-]
  mass: 10.0                  # M_b [kg] each (so rho_b = M_b / (A_b L) = 2000 kg/m^3)
  area: 5.0e-3                # A_b [m^2] (5000 mm^2)
  second_moment: 5.0e-7       # I_b [m^4] (0.5e6 mm^4)
  youngs_modulus: 117.0e9     # E_b [Pa] (117 GPa)
  length: 1.0                 # L [m] (100 cm)
  tip_radius: 1.5             # R [m] (150 cm); must equal disk.outer_radius + length
  stagger_deg: 60.0           # beta [deg], chord to engine axis at the tip
  damping_ratio: 0.0          # zeta_b [-] (Eq. 2); not given
  chord: 0.35                 # c [m] (35 cm)
unbalance:
  moment: 10.0                # m_r [kg m] (1e6 g cm: one 10 kg blade at r + L/2)
  phase_deg: 0.0              # phi [deg] at t = 0
  axial_offset: 0.125         # [m] from the disk centre: D_L / 2 (the W' D_L/2 term of Eq. 33)
