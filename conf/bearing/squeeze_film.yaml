# Damped bearings: squeeze-film dampers at b2 and b3 with asymmetric stiffness and damping and a small
# cross-coupled (journal-like) stiffness. Illustrative values, not from the paper: direct stiffness
# around the fitted rolling-element values, x about 10 % stiffer than y; the modal stage reports the
# log decrement they give. Keys and units as in rolling_element.yaml; capacity is not from the paper.
type: squeeze_film
b1: {position: 0.0,  kxx: 1.0e9,   kxy: 0.0,    kyx: 0.0,     kyy: 1.0e9,   cxx: 0.0,    cxy: 0.0, cyx: 0.0, cyy: 0.0,    bxx: 0.0, byy: 0.0, capacity: 2.0e7}
b2: {position: 3.0,  kxx: 3.9e7,   kxy: 1.0e6,  kyx: -1.0e6,  kyy: 3.6e7,   cxx: 4.0e4,  cxy: 0.0, cyx: 0.0, cyy: 3.5e4,  bxx: 0.0, byy: 0.0, capacity: 2.0e7}
b3: {position: 3.25, kxx: 7.9e6,   kxy: 5.0e5,  kyx: -5.0e5,  kyy: 7.2e6,   cxx: 2.0e4,  cxy: 0.0, cyx: 0.0, cyy: 1.8e4,  bxx: 0.0, byy: 0.0, capacity: 2.0e7}
