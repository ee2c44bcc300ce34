# @package _global_
# Fig. 9: the disk movement after the loss with the rigid case 7 cm from the tips (clearance / R =
# 0.0467) and the gap filled by a lining of K_rub = 0 (air gap), 5, 10 and 20 MN/m.
#   python -m pipeline -m +experiment=filler_study hydra/launcher=joblib
stage: transient
clearance: 7.0
hydra:
  sweeper:
    params:
      rub: air_gap,filler_5,filler_10,filler_20
