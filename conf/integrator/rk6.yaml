# Butcher's seven-stage sixth-order Runge-Kutta method, the paper's choice (J.C. Butcher 1964).
defaults:
  - rk4
  - _self_

method: rk6
