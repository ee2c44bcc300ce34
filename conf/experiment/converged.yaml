# @package _global_
# The convergence check of the default model: twice its shaft and blade functions (Legendre, m = 24,
# n = 8; the bearings' fit moves by < 0.1 % with them). The 5 cm headline numbers move by the amounts in
# docs/paper-notes.md, "Convergence" (benchmarks/convergence_table.py).
#   python -m pipeline +experiment=converged stage=transient clearance=5
model:
  shaft_basis: legendre
  shaft_modes: 24
  blade_modes: 8
