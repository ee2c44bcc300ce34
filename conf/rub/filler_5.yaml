# A filler lining of stiffness K_rub = 5 MN/m between the blade tips and the rigid case (Figs. 9, 15).
defaults:
  - air_gap
  - _self_

name: filler_5
filler_stiffness: 5.0e+06
