# @package _global_
# The paper's model, one switch away from the converged default (docs/paper-notes.md, "The paper's
# choices"): the 1 - cos shaft basis (Eqs. 26-27) with 6 functions, the blade angles frozen in the
# eigen-analysis, no in-plane spin softening, Eq. 25 without the unbalances' reaction on the spin, the
# tip's gap c . e_r - 1/2 int eta'^2 (Eq. 20's reach without the tilt and the case's curvature), and
# the bearings fitted to the paper's system modes on this model (bearing/damped_paper.yaml).
#   python -m pipeline +experiment=paper
#   python -m pipeline +experiment=[paper,full_rub] bearing=rolling_element_paper
defaults:
  - override /bearing: damped_paper

model:
  shaft_basis: paper
  shaft_modes: 6
  blade_modes: 4
  blade_cutoff_hz: null        # the 4 functions themselves
  blade_model: modal
  blade_angles: frozen
  spin_softening: false
speed:
  spin_reaction: false
rub:
  tip_position: paper
  case_stiffness: 1.0e9       # the rigid case as a 1 GN/m penalty at the tip (the paper gives none), no series
  blade_compliance: false     # spring of the blade's axial stiffness
