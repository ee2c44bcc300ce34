# Error-controlled RK4 (solvers.rk.RK43): the classical RK4 solution with the third-order estimate of its
# first-same-as-last fifth stage. integrator.step is its ceiling (auto: 0.9 x the stability limit on the
# rotor's fastest mode); below it each step keeps the local error within the tolerances, shorter while a
# tip touches the case, landing on every sample time (solvers/transient/adaptive.py).
defaults:
  - rk4
  - _self_

method: rk43
