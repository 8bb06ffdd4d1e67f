# Paper shaft 3, the CVT rear axle on the paper's chosen 32/25 tube, with its load cases GENERATED
# from the kart with the FULL load path (docs/VEHICLE.md): the twin of loadcases/cvt_rear_axle.yaml
# (same geometry, supports, keys and fatigue cycle).
#
# Vehicle and drivetrain numbers are the paper's (Kumar, Mathur, Natu 2020; DIGEST "Vehicle",
# "Shaft 2", "Shaft 3", "Acceleration model"). The generator reproduces the hand calculation's
# inputs: W_rA 1072.4 N, W_rB 837.8 N, MtA2 = Te2·Cmax·Sr2 = 128.79 N·m, start-up Cmax 3.55.
# What the paper leaves out and this file adds (each stated in the case descriptions):
# - chain pull at the 47-tooth, 0.25 in sprocket: T / 47.5 mm (2.71 kN at Cmax), along the chain
#   line, ASSUMED horizontal toward the jackshaft ahead of the axle (chain_angle 0);
# - tractive and braking forces at the tyre contact, T / rg, horizontal;
# - the caliper reaction Tb / r_c at the disc: pad radius 80 mm and caliper BEHIND the axle at axle
#   height (270° about +x from +y) are ASSUMED (the paper gives neither);
# - two cornering cases (inside wheel lifted: one wheel carries the whole axle load and torque, the
#   lateral tyre force μ·W acts at the contact patch, rg below the hub);
# - physical weight directions (the paper's free body: `mounted_weights: as-paper`).
name: CVT rear axle (paper shaft 3), vehicle-derived loads, full load path
shaft: ../geometry/cvt_rear_axle.yaml
material: AISI 1020 as rolled   # DIN 743 (see the library, `shaftfem materials`): structural-steel class, the paper's
                                # sigma_B 394.72 / sigma_S 294.74 MPa at d_B 16 mm (an unalloyed steel as rolled)
surface: {outer: machined, bore: hot-rolled, keyseat: machined}   # the tube's bore is as rolled, not turned (assumed)
reliability: 0.99
supports:
  - {name: bearing-left,  x: 125, width: 20}
  - {name: bearing-right, x: 755, width: 20, axial: true}
vehicle:
  mass: 160                    # kg (Table 1)
  g: 9.8                       # m/s², the paper's value
  rear_weight_fraction: 0.63
  wheel_radius: 139.7          # mm
  wheelbase: 1100              # mm
  cg_height: 150.4             # mm
  tyre_mu: 0.85
  slip_ratio: 1.25
  top_speed: 90 km/h
  acceleration: 3.867          # m/s²: the paper's W_rA acceleration (first-gear average, Table 3)
  braking: {deceleration_g: 0.7, torque: 153.58}   # the paper brakes from 70 km/h: no load depends on that speed
  wheel_hubs: {left: 0, right: 880, width: 40}
  mounted_weights: physical
  load_path: full              # chain_pull, tyre_forces, caliper, lateral
  cases:
    acceleration:
      kind: acceleration       # CVT at Cmax (3.9)
      torque_wheel: right      # as the hand-written file
      description: full CVT ratio 3.9, a = 3.867 m/s², torque reacted by the right wheel
    top-speed:
      kind: top-speed          # CVT at Cmin (0.95), no load transfer
      torque_wheel: right
      description: CVT ratio 0.95, no acceleration (the paper's fatigue start state, +31.37 N·m)
    braking:
      kind: braking
      torque_wheel: right
      description: 0.7 g stop, all braking on the rear axle, one wheel reacts the brake torque
    cornering-left-lifted:
      kind: cornering          # corner exit at Cmax: drive torque, static axle load, lateral μ·W
      inside: left
      ratio: 3.9
      description: inside (left) wheel lifted, corner exit at full CVT ratio
    cornering-right-lifted:
      kind: cornering
      inside: right
      ratio: 3.9
      description: inside (right) wheel lifted, corner exit at full CVT ratio
drivetrain:
  type: cvt
  shaft: rear-axle
  engine:                      # Honda Activa 2019 125 (Tables 10-11)
    name: Honda Activa 125
    max_torque: 10.54          # N·m
    max_torque_speed: 5000     # rpm
    max_power: 8.65 kW         # the paper's Part-B power (Table 10 prints 8.63 PS = 6.35 kW)
    max_power_speed: 6500      # rpm
    max_speed: 8125            # rpm
    idle_speed: 1625           # rpm
  primary_reduction: 1.0
  cvt_ratio: {max: 3.9, min: 0.95}   # Gaged GX9
  sprocket_ratio: 3.133        # Sr2 as the paper rounds 47/15
  chain: {pitch: 0.25 in, driver_teeth: 15, driven_teeth: 47}
  sprocket: {x: 200, width: 50, mass: 4, chain_angle: 0}
  disc: {x: 680, width: 50, mass: 3, caliper_radius: 80, caliper_angle: 270}
  bearings: {type: self-aligning ball}
# Keys: each pair shares its hub's torque as DIN 6892 counts two keys (2 × 0.75, the default);
# the paper's twin file writes `sharing: 1`, its hand calculation's one key carrying it all.
keys:
  - {name: sprocket keys, keyseats: [sprocket-a, sprocket-b], standard: DIN 6885 A, width: 4, height: 4, t1: 2.5, material: SS 304}
  - {name: disc keys,     keyseats: [disc-a, disc-b], standard: DIN 6885 A, width: 4, height: 4, t1: 2.5, material: SS 304}
fatigue:
  cycle: all                     # the worst cycle over every case and every pair of cases
                                  # (the paper's runs cycled [top-speed, braking] only)
  rotating: true
  criterion: goodman
  standards: [shigley, din743]   # both reported; Shigley (the first) governs the verdict. DIN 743-1
                                 # case 2 (din743: {case: 2}, the default); its tube keyseats are flagged
                                 # not valid (1 mm ligaments; solid-shaft tests)
  design_life: 1.0e6
required_fos: {static: 1.5, fatigue: 1.5, key: 1.5}
# Duty: one lap of a kart track from the vehicle's acceleration model (examples/kart_lap.py,
# loads/lap.py; the lap length, corner count and corner speed are assumed, the rest is the paper's).
duty:                          # one lap: 1200 m lap, 8 corners at 30 km/h, peak 88.17 km/h (top 92.01 km/h), braking 6.86 m/s²; the paper's acceleration model (loads.lap)
  block: lap
  distance_km: 1.2
  duration_h: 0.01891       # 68.1 s
  miner: haibach
  events:                       # (state, shaft revolutions) per corner, eight corners
    - {case: braking, revolutions: 44.0}
    - {case: acceleration, revolutions: 4.1}
    - {case: top-speed, revolutions: 154.5}
    - {case: braking, revolutions: 44.0}
    - {case: acceleration, revolutions: 4.1}
    - {case: top-speed, revolutions: 154.5}
    - {case: braking, revolutions: 44.0}
    - {case: acceleration, revolutions: 4.1}
    - {case: top-speed, revolutions: 154.5}
    - {case: braking, revolutions: 44.0}
    - {case: acceleration, revolutions: 4.1}
    - {case: top-speed, revolutions: 154.5}
    - {case: braking, revolutions: 44.0}
    - {case: acceleration, revolutions: 4.1}
    - {case: top-speed, revolutions: 154.5}
    - {case: braking, revolutions: 44.0}
    - {case: acceleration, revolutions: 4.1}
    - {case: top-speed, revolutions: 154.5}
    - {case: braking, revolutions: 44.0}
    - {case: acceleration, revolutions: 4.1}
    - {case: top-speed, revolutions: 154.5}
    - {case: braking, revolutions: 44.0}
    - {case: acceleration, revolutions: 4.1}
    - {case: top-speed, revolutions: 154.5}
