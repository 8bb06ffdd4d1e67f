# Paper shaft 1, the manual-gearbox rear axle, with its load cases GENERATED from the kart
# (vehicle: / drivetrain:, docs/VEHICLE.md) instead of written by hand: the twin of
# loadcases/manual_rear_axle.yaml (same geometry, supports, keys and fatigue cycle).
#
# Every number below is the paper's (Kumar, Mathur, Natu 2020; DIGEST "Vehicle", "Shaft 1",
# "Acceleration model"). The generator reproduces the hand calculation's inputs: W_rA 1072.4 N,
# W_rB 837.8 N, MtA1 = Te1·Pr1·G1·Sr1 = 153.02 N·m, and the 125 mm overhang moment 67.03 N·m.
# Differences from the hand-written file, on purpose:
# - mounted weights physical (down) against wheel loads pushed up by the ground; the paper's free
#   body (weights in the sense of the wheel loads) is `mounted_weights: as-paper`. The sagging of
#   the weights adds to the overhang moment between the bearings (+3.9 N·m at the sprocket).
# - the load path stays the paper's: the manual kart's sprocket teeth are not in the paper, so
#   no chain pull can be derived (see cvt_rear_axle_vehicle.yaml for the full load path).
name: Manual-gearbox rear axle (paper shaft 1), vehicle-derived loads
shaft: ../geometry/manual_rear_axle.yaml
material: AISI 1020 as rolled   # DIN 743 (see the library, `shaftfem materials`): structural-steel class, the paper's
                                # sigma_B 394.72 / sigma_S 294.74 MPa at d_B 16 mm (an unalloyed steel as rolled)
surface: {outer: machined, bore: hot-rolled, keyseat: machined}   # the tube's bore is as rolled, not turned (assumed)
reliability: 0.99
supports:
  - {name: bearing-left,  x: 125, width: 20, axial: true}
  - {name: bearing-right, x: 755, width: 20}
vehicle:
  mass: 160                    # kg, kart with driver (Table 1)
  g: 9.8                       # m/s², the paper's value
  rear_weight_fraction: 0.63
  wheel_radius: 139.7          # mm (0.1397 m)
  wheelbase: 1100              # mm
  cg_height: 150.4             # mm
  tyre_mu: 0.85
  slip_ratio: 1.25             # wheel surface speed / kart speed (Table 1 "S")
  top_speed: 90 km/h           # design target (Table 1)
  acceleration: {speed: 30.35 km/h, time: 2.18 s}   # first-gear average, Table 3 (3.867 m/s²)
  braking: {deceleration_g: 0.7, torque: 153.58}   # Table 1 (Tb given; from 70 km/h, which no load depends on)
  wheel_hubs: {left: 0, right: 880, width: 40}
  mounted_weights: physical
  load_path: paper
  cases:
    acceleration:
      kind: acceleration
      gear: 1
      torque_wheel: left        # as the hand-written file: the far wheel from the sprocket
      description: first gear, a = 3.867 m/s², full torque through the left wheel
    braking:
      kind: braking
      torque_wheel: right
      description: 0.7 g stop, all braking on the rear axle, brake torque reacted by the right wheel
    fifth-gear:
      kind: acceleration        # the paper's fatigue end state: 5th-gear torque, accelerating loads held
      gear: 5
      torque_wheel: left
      description: the paper's fatigue end state, 5th gear torque with the acceleration case's vertical loads
drivetrain:
  type: manual
  shaft: rear-axle
  engine:                      # Honda Stunner CBF 125 (Table 1)
    name: Honda Stunner CBF 125
    max_torque: 11             # N·m
    max_torque_speed: 6250     # rpm
    max_power_speed: 8000      # rpm
    max_speed: 10000           # rpm
  primary_reduction: 3.35
  gears: [3.076, 1.944, 1.473, 1.19, 1.038]
  sprocket_ratio: 1.35         # Sr1 (teeth not given in the paper)
  sprocket: {x: 645, width: 50, mass: 4}   # kg, "about twice the real mass" (paper)
  disc: {x: 200, width: 50, mass: 3}
  bike:                        # the acceleration model's bike data (Table 3)
    gear_accelerations: [5.88, 3.724, 2.814, 2.282, 1.9852]   # m/s², A1..A5
    sprocket_ratio: 3.071      # Srb
    wheel_radius: 309.4        # mm: rw = Srb·A_i/α_i from Table 3 (5.88 m/s² -> 58.34 rad/s²)
  shift_time: 1.0              # s per gear change (paper)
  bearings: {type: self-aligning ball}   # plummer blocks with self-aligning inserts (assumed)
# Keys: each pair shares its hub's torque as DIN 6892 counts two keys (2 × 0.75, the default);
# the paper's twin file writes `sharing: 1`, its hand calculation's one key carrying it all.
keys:
  - {name: sprocket keys, keyseats: [sprocket-a, sprocket-b], standard: DIN 6885 A, width: 4, height: 4, t1: 2.5, material: SS 304}
  - {name: disc keys,     keyseats: [disc-a, disc-b], standard: DIN 6885 A, width: 4, height: 4, t1: 2.5, material: SS 304}
fatigue:
  cycle: all                     # the worst cycle over every case and every pair of cases
                                  # (the paper's runs cycled [acceleration, fifth-gear] only)
  rotating: true
  criterion: goodman
  standards: [shigley, din743]   # both reported; Shigley (the first) governs the verdict. DIN 743-1
                                 # case 2 (din743: {case: 2}, the default); its tube keyseats are flagged
                                 # not valid (1 mm ligaments; solid-shaft tests)
  design_life: 1.0e6
required_fos: {static: 1.5, fatigue: 1.5, key: 1.5}
# Duty: one lap of a kart track from the vehicle's acceleration model (examples/kart_lap.py,
# loads/lap.py; the lap length, corner count and corner speed are assumed, the rest is the paper's).
duty:                          # one lap: 1200 m lap, 8 corners at 30 km/h, peak 69.6 km/h (top 90 km/h), braking 6.86 m/s²; the paper's acceleration model (loads.lap)
  block: lap
  distance_km: 1.2
  duration_h: 0.02273       # 81.8 s
  miner: haibach
  events:                       # (state, shaft revolutions) per corner, eight corners
    - {case: braking, revolutions: 25.3}
    - {case: fifth-gear, revolutions: 182.0}
    - {case: braking, revolutions: 25.3}
    - {case: fifth-gear, revolutions: 182.0}
    - {case: braking, revolutions: 25.3}
    - {case: fifth-gear, revolutions: 182.0}
    - {case: braking, revolutions: 25.3}
    - {case: fifth-gear, revolutions: 182.0}
    - {case: braking, revolutions: 25.3}
    - {case: fifth-gear, revolutions: 182.0}
    - {case: braking, revolutions: 25.3}
    - {case: fifth-gear, revolutions: 182.0}
    - {case: braking, revolutions: 25.3}
    - {case: fifth-gear, revolutions: 182.0}
    - {case: braking, revolutions: 25.3}
    - {case: fifth-gear, revolutions: 182.0}
