# The bearings of conf/rotor/overhung_fan.yaml (that rotor selects them): a rear ball bearing and a front
# roller bearing on a squeeze-film damper. Keys and units as in rolling_element.yaml.
type: overhung_fan
b1: {position: 0.4,  kxx: 8.0e7, kxy: 0.0, kyx: 0.0, kyy: 8.0e7, cxx: 1.5e3, cxy: 0.0, cyx: 0.0, cyy: 1.5e3, bxx: 0.0, byy: 0.0, capacity: 5.0e6}
b2: {position: 1.3,  kxx: 1.2e8, kxy: 0.0, kyx: 0.0, kyy: 1.2e8, cxx: 8.0e3, cxy: 0.0, cyx: 0.0, cyy: 8.0e3, bxx: 0.0, byy: 0.0, capacity: 5.0e6}
