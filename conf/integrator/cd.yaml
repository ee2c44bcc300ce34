# The explicit central-difference rule (solvers.rk.CentralDifference; Verlet, explicit Newmark beta = 0,
# gamma = 1/2) of the second-order equations: one evaluation a step where RK4 takes four, second order, no
# numerical damping; a fixed step (auto: half its stability limit h omega < 2 on the rotor with the tips on
# the case; 8 us on the exact blades, docs/paper-notes.md "Which rule, then").
defaults:
  - rk4
  - _self_

method: cd
