# Spin-speed law: table (see torque_balance.yaml for the keys).
defaults:
  - torque_balance
  - _self_

kind: table
