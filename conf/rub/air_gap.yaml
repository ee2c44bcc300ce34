# Air gap between the blade tips and the rigid case: no filler lining (K_rub = 0, Fig. 3).
name: air_gap
filler_stiffness: 0.0       # K_rub [N/m] of the case filler lining; 0 = air gap
full_circumference: false   # true = 360 deg rub (all blades in contact, the mu K_rub skew terms)
friction_static: 0.1        # mu_static [-] (Table 1)
friction_dynamic: 0.01      # mu_dyn [-] (Table 1)
