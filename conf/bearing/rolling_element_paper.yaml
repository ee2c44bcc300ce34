# rolling_element.yaml fitted on the paper's model (shaft basis 1 - cos, m = 6): b2 and b3 such that the
# rest frequencies are the paper's 14.86 Hz and 44.49 Hz on that model. With the paper preset:
#   python -m pipeline +experiment=[paper,full_rub] bearing=rolling_element_paper
#   python -m pipeline stage=modal fit_bearings=true +experiment=paper bearing=rolling_element   (the fit)
defaults:
  - rolling_element
  - _self_

type: rolling_element_paper
b2: {kxx: 3.7550028e7, kyy: 3.7550028e7}
b3: {kxx: 7.5393326e6, kyy: 7.5393326e6}
