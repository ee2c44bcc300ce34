# A filler lining of stiffness K_rub = 10 MN/m between the blade tips and the rigid case (Figs. 9, 15).
defaults:
  - air_gap
  - _self_

name: filler_10
filler_stiffness: 1.0e+07
