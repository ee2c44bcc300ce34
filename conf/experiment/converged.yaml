# @package _global_
# The convergence check of the default model: twice its shaft functions (Legendre, m = 24; the bearings' fit
# moves by < 0.1 % with them) and twice its blade's cut-off (the 20 functions' modes below 6 kHz and the static
# shapes). The 5 cm headline numbers move by the amounts in docs/paper-notes.md, "Convergence"
# (benchmarks/convergence_table.py).
#   python -m pipeline +experiment=converged stage=transient clearance=5
model:
  shaft_basis: legendre
  shaft_modes: 24
  blade_modes: 20
  blade_cutoff_hz: 6000.0
