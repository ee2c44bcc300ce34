# 360 deg rub (Fig. 16): every blade tip presses a filler lining of K_rub = 10 MN/m with a 1 mm interference.
defaults:
  - air_gap
  - _self_

name: full_360
filler_stiffness: 1.0e+07
filler_gap: -1.0e-3
