# The rub case (solvers.transient.RubCase; keys = its fields, SI units), and the base that every other
# rub option extends. Air gap: no lining (K_rub = 0, Fig. 3); the rigid case sits `clearance` [cm]
# (top-level key) from the tips.
name: air_gap
casing: true                  # false: no case at all, the tips never touch (rub=none)
filler_stiffness: 0.0         # K_rub [N/m] of the lining (each of the N tips sees 2 K_rub / N: K_rub for a full circle, Eq. 20); 0 = air gap
filler_gap: 0.0               # radial gap from the blade tips to the lining's surface [m] (negative: interference, the 360 deg rub)
shear_strength: 5.0e6         # tau [Pa] of the lining: a tip skates if 2 K_rub / N < 2 tau c, cuts it otherwise (Section 4); not in the paper
filler_density: 500.0         # rho_c [kg/m^3] of the lining (ploughing torque, Eq. 23); not in the paper
friction_static: 0.1          # mu_static [-] (Table 1)
friction_dynamic: 0.01        # mu_dyn [-] (Table 1), <= friction_static
friction_velocity: 0.1        # tanh regularisation velocity of the Coulomb friction [m/s]
stribeck_velocity: 1.0        # static-to-dynamic friction decay velocity [m/s]
case_stiffness: 1.0e10        # k [N/m^e] of the case at one tip, F = k delta^e + c delta': the indentation stiffness of a
                              # titanium case under the tip section (Boussinesq flat punch 2aE/(1-nu^2), a = sqrt(A_b/pi):
                              # 9.8e9 N/m); the case's global deflection left out; larger = towards the rigid case
case_exponent: 1.0            # e: 1 linear, 1.5 Hertzian contact (the paper's concluding remark)
case_damping: 0.0             # c [N s/m] of the contact with the case
blade_compliance: true        # modal blade (inextensible): the case in series with the blade's axial stiffness
                              # E_b A_b / L (linear law); the exact blade has its own stretch either way
wear_bins: 360                # circumferential cells of the lining's wear record
tip_position: complete        # complete: the tip's second-order position on the tilted, displaced disk against
                              # the circular case, with the moments of the contact | paper: the paper's gap c.e_r - 1/2 int eta'^2
