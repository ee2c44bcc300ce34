# damped.yaml fitted on the paper's model (shaft basis 1 - cos, m = 6; +experiment=paper): b2 and b3 such
# that the damped rest frequencies are the paper's 14.86 Hz and 44.49 Hz on that model:
#   python -m pipeline stage=modal fit_bearings=true +experiment=paper
defaults:
  - damped
  - _self_

type: damped_paper
b2: {kxx: 3.4914858e7, kyy: 3.4914858e7}
b3: {kxx: 7.4804239e6, kyy: 7.4804239e6}
