# No case at all: the tips never touch (the clearance unused). With transient.blade_loss=false, a plain
# unbalance run-down of the rotor through its critical speeds:
#   python -m pipeline stage=transient rub=none transient.blade_loss=false speed=constant_deceleration
defaults:
  - air_gap
  - _self_

name: none
casing: false                 # no case (the keys of air_gap.yaml stay, unused)
