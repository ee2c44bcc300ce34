# A filler lining of stiffness K_rub = 20 MN/m between the blade tips and the rigid case (Figs. 9, 15).
defaults:
  - air_gap
  - _self_

name: filler_20
filler_stiffness: 2.0e+07
