# Paper shaft 2, the CVT jackshaft, with its load cases GENERATED from the drivetrain
# (docs/VEHICLE.md): the twin of loadcases/jackshaft.yaml (same geometry, supports, keys, cycle).
#
# Numbers are the paper's (Kumar, Mathur, Natu 2020; DIGEST "Shaft 2", "Shaft 3"): Mt2 = Te2·Cmax
# = 41.106 N·m, top speed Te2·Cmin = 10.013 N·m; the CVT (6.35 kg) hangs on its own mount (not
# carried by the jackshaft, as in the hand calculation), the 2 kg driver sprocket at mid-span.
# Added to the hand calculation: the chain pull at the 15-tooth, 0.25 in driver sprocket,
# T / 15.27 mm = 2.69 kN at Cmax, along the chain line back to the axle, ASSUMED horizontal
# (chain_angle 180°: toward −z, the axle behind). The vehicle data give the start-up check
# (Cmax needed 3.55) and the acceleration model's duty cycle.
name: CVT jackshaft (paper shaft 2), vehicle-derived loads with chain pull
shaft: ../geometry/jackshaft.yaml
material: AISI 1020 as rolled   # DIN 743 (see the library, `shaftfem materials`): structural-steel class, the paper's
                                # sigma_B 394.72 / sigma_S 294.74 MPa at d_B 16 mm (an unalloyed steel as rolled)
surface: {outer: machined, bore: hot-rolled, keyseat: machined}   # the tube's bore is as rolled, not turned (assumed)
reliability: 0.99
supports:
  - {name: bearing-left,  x: 0,   width: 10, axial: true}
  - {name: bearing-right, x: 200, width: 10}
vehicle:
  mass: 160
  g: 9.8
  rear_weight_fraction: 0.63
  wheel_radius: 139.7
  wheelbase: 1100
  cg_height: 150.4
  tyre_mu: 0.85
  slip_ratio: 1.25
  top_speed: 90 km/h
  braking: {deceleration_g: 0.7, torque: 153.58}
  load_path: {chain_pull: true}
  cases:
    acceleration:
      kind: acceleration
      description: full CVT ratio 3.9 at the peak torque
    top-speed:
      kind: top-speed
      description: CVT ratio 0.95
drivetrain:
  type: cvt
  shaft: jackshaft
  engine:
    name: Honda Activa 125
    max_torque: 10.54
    max_torque_speed: 5000
    max_power: 8.65 kW
    max_power_speed: 6500
    max_speed: 8125
    idle_speed: 1625
  primary_reduction: 1.0
  cvt_ratio: {max: 3.9, min: 0.95}
  sprocket_ratio: 3.133
  chain: {pitch: 0.25 in, driver_teeth: 15, driven_teeth: 47}
  cvt: {x: 20, width: 40, mass: 6.35, carried: false}
  sprocket: {x: 100, width: 30, mass: 2, chain_angle: 180}
  bearings: {type: deep-groove ball}
# Keys: each pair shares its hub's torque as DIN 6892 counts two keys (2 × 0.75, the default);
# the paper's twin file writes `sharing: 1`, its hand calculation's one key carrying it all.
keys:
  - {name: cvt keys,      keyseats: [cvt-a, cvt-b],           height: "3/32 in", material: SS 304}
  - {name: sprocket keys, keyseats: [sprocket-a, sprocket-b], height: "3/32 in", material: SS 304}
fatigue:
  cycle: all                     # the worst cycle over every case and every pair of cases
                                  # (the paper's runs cycled [acceleration, top-speed] only)
  rotating: true
  criterion: goodman
  standards: [shigley, din743]   # both reported; Shigley (the first) governs the verdict. DIN 743-1
                                 # case 2 (din743: {case: 2}, the default)
  design_life: 1.0e6
required_fos: {static: 1.5, fatigue: 1.5, key: 1.5}
