# Dormand and Prince's 5(4) pair, error-controlled (solvers.rk.DP54). Its stability on the imaginary axis ends
# at |h lambda| = 1 (RK4's at 2.83), so on the rotor's lightly damped blade modes its ceiling is a third of
# rk43's: for smooth, well-damped models.
defaults:
  - rk4
  - _self_

method: dp54
