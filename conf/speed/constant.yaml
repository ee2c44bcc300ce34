# Spin-speed law: constant (see torque_balance.yaml for the keys).
defaults:
  - torque_balance
  - _self_

kind: constant
