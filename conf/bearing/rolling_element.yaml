# The paper's rolling-element (ball/roller) bearings: no damping, isotropic (Table 1: z = 0, 3.00, 3.25 m).
# The paper gives no stiffness. b1 is a stiff location bearing (1 GN/m, held fixed); b2 and b3 were
# fitted so that the first two shaft-dominated modes at rest are the paper's 14.86 Hz and 44.49 Hz:
#   python -m pipeline stage=modal fit_bearings=true bearing=rolling_element   (writes bearing_fit.parquet)
# on the default model: 28 flexible blades (Eq. 13 geometric basis, n = 4), Legendre shaft basis, m = 12
# (the paper's model, +experiment=paper, takes rolling_element_paper.yaml: the fit on its basis, m = 6).
# Keys: position [m]; kxx, kxy, kyx, kyy [N/m]; cxx, cxy, cyx, cyy [N s/m];
# bxx, byy moment stiffness of a long bearing [N m/rad]; capacity [N] (load at which it fails; the
# paper gives none, 20 MN is a placeholder that the transient stage uses for bearing failure).
type: rolling_element
b1: {position: 0.0,  kxx: 1.0e9,        kxy: 0.0, kyx: 0.0, kyy: 1.0e9,        cxx: 0.0, cxy: 0.0, cyx: 0.0, cyy: 0.0, bxx: 0.0, byy: 0.0, capacity: 2.0e7}
b2: {position: 3.0,  kxx: 5.4759596e7,  kxy: 0.0, kyx: 0.0, kyy: 5.4759596e7,  cxx: 0.0, cxy: 0.0, cyx: 0.0, cyy: 0.0, bxx: 0.0, byy: 0.0, capacity: 2.0e7}
b3: {position: 3.25, kxx: 1.0484611e7,  kxy: 0.0, kyx: 0.0, kyy: 1.0484611e7,  cxx: 0.0, cxy: 0.0, cyx: 0.0, cyy: 0.0, bxx: 0.0, byy: 0.0, capacity: 2.0e7}
