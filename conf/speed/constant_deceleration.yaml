# Spin-speed law: constant_deceleration (see torque_balance.yaml for the keys).
defaults:
  - torque_balance
  - _self_

kind: constant_deceleration
