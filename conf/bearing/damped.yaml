# The default supports: the paper's rolling-element bearings (rolling_element.yaml) on damped
# supports, i.e. squeeze-film dampers at b2 and b3, isotropic. The paper gives no damping value
# (Section 3: ball and roller bearings "have practically no damping"; Section 8.1: "the presence of
# damping in the bearing support [D]_b plays a significant role"). Without any damping our run-down
# through the first forward critical (about 2000 rpm) runs away; 4e4 / 2e4 N s/m is the least round
# value that holds every job of the clearance study (docs/paper-notes.md, "Bearing damping").
# b2 and b3 stiffness refitted with this damping so that the damped rest frequencies of the default
# (converged) model are the paper's 14.86 Hz and 44.49 Hz:
#   python -m pipeline stage=modal fit_bearings=true
# (the paper's model, +experiment=paper, takes damped_paper.yaml: the same fit on its shaft basis).
# Keys and units as in rolling_element.yaml; capacity is not from the paper.
type: damped
b1: {position: 0.0,  kxx: 1.0e9,        kxy: 0.0, kyx: 0.0, kyy: 1.0e9,        cxx: 0.0,    cxy: 0.0, cyx: 0.0, cyy: 0.0,    bxx: 0.0, byy: 0.0, capacity: 2.0e7}
b2: {position: 3.0,  kxx: 5.1630763e7,  kxy: 0.0, kyx: 0.0, kyy: 5.1630763e7,  cxx: 4.0e4,  cxy: 0.0, cyx: 0.0, cyy: 4.0e4,  bxx: 0.0, byy: 0.0, capacity: 2.0e7}
b3: {position: 3.25, kxx: 1.0431460e7,  kxy: 0.0, kyx: 0.0, kyy: 1.0431460e7,  cxx: 2.0e4,  cxy: 0.0, cyx: 0.0, cyy: 2.0e4,  bxx: 0.0, byy: 0.0, capacity: 2.0e7}
