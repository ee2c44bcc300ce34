# Spin-speed law: exponential (see torque_balance.yaml for the keys).
defaults:
  - torque_balance
  - _self_

kind: exponential
