# @package _global_
# The study of Section 8.1: the clearances of Fig. 13 with and without filler (Figs. 13-15), on the
# default damped supports (bearing=damped). With the paper's undamped bearings
# (bearing=rolling_element) the run-down through the first forward critical runs away and the jobs
# at >= 5 cm end 'diverged' (docs/paper-notes.md).
#   python -m pipeline -m +experiment=clearance_study hydra/launcher=joblib
stage: transient
hydra:
  sweeper:
    params:
      clearance: 1,2,4,5,7,10,12
      rub: air_gap,filler_10,filler_20
