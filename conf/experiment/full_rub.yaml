# @package _global_
# Fig. 16: a 360 deg rub (every tip presses a K_rub = 10 MN/m lining, mu_dyn = 0.01) at a constant
# 3000 rpm held by the drive, on the paper's undamped rolling-element bearings, with no unbalance but
# the residual one: the backward whirl grows (docs/paper-notes.md, "Stability"). The default damped
# supports make this rub stable at mu = 0.01 ("more stable with increasing damping", Section 8.1).
# Compare with a local rub: +experiment=full_rub rub=air_gap clearance=0.5
#   python -m pipeline +experiment=full_rub
defaults:
  - override /bearing: rolling_element
  - override /rub: full_360
  - override /speed: constant

stage: transient
clearance: 20.0
rotor:
  unbalance:
    moment: 0.0     # no blade loss: only the nominal (residual) unbalance of transient.residual_unbalance
transient:
  duration: 6.0
  decimate: 5
