# A filler lining of stiffness K_rub = 5 MN/m between the blade tips and the rigid case (Figs. 9, 15).
name: filler_5
filler_stiffness: 5.0e+06     # K_rub [N/m] of the lining on the rotor (each of the N tips sees 2 K_rub / N: K_rub for a full circle, Eq. 20)
full_circumference: false   # true = 360 deg rub (all blades in contact, the mu K_rub skew terms)
friction_static: 0.1        # mu_static [-] (Table 1)
friction_dynamic: 0.01      # mu_dyn [-] (Table 1)
filler_gap: 0.0             # radial gap from the blade tips to the filler surface [m] (negative: interference)
shear_strength: 5.0e6       # tau [Pa] of the filler: skating if k_f < 2 tau c, cutting otherwise (Section 4); not in the paper
filler_density: 500.0       # rho_c [kg/m^3] of the filler (ploughing torque, Eq. 23); not in the paper
