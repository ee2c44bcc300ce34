# @package _global_
# The converged discretisation: Legendre shaft basis with 12 functions (the paper's 1 - cos basis
# converges slowly with a tip mass, docs/paper-notes.md) and 8 blade functions, with b2 and b3 refitted
# so that the damped rest frequencies are still the paper's 14.86 / 44.49 Hz:
#   python -m pipeline stage=modal fit_bearings=true model.shaft_basis=legendre model.shaft_modes=12
# Any stage; e.g.  python -m pipeline +experiment=converged stage=transient clearance=5
model:
  shaft_basis: legendre
  shaft_modes: 12
  blade_modes: 8
bearing:
  b2: {kxx: 5.1630763e7, kyy: 5.1630763e7}
  b3: {kxx: 1.0431460e7, kyy: 1.0431460e7}
