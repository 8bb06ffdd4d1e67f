# Paper shaft 3: CVT rear axle, the paper's chosen 32/25 tube (DIGEST "Shaft 3").
#
# Assumptions (positions are not in the paper; see geometry/cvt_rear_axle.yaml):
# - wheels at the axle ends (x = 0, 880 mm), bearings 125 mm inboard (the paper's overhang),
#   sprocket hub at 200 mm, disc hub at 680 mm (the contract's example layout).
# - Vertical loads per wheel: accelerating W_rA/2 = 536.25 N, braking W_rB/2 = 418.9 N (DIGEST),
#   steady top speed m·g·wr/2 = 160·9.8·0.63/2 = 493.92 N. Sprocket 4 kg (39.2 N), disc 3 kg (29.4 N)
#   downward, as the paper takes the same mounted masses as shaft 1.
# - The paper's free-body diagram (reproduced here on purpose): the wheel loads and the component
#   weights act in the SAME sense on the axle resting on its bearings, so the bearing reactions sum
#   to W_r + 7 kg·g (paper: 569.23 + 572.124 = 1141.35 N = 1072.5 + 68.6, DIGEST). Physically the
#   ground pushes the wheels up while the weights pull down, which ADDS the weights' bending to the
#   overhang moment between the bearings (+3.9 N·m, +6 % at the manual axle's sprocket). These files
#   reproduce the hand calculation; the *_vehicle.yaml twins use the physical directions.
# - Torque path: one wheel (the right, far from the sprocket) reacts the whole torque, which is
#   what the hand calculation's "full torque at the section of full bending" implies.
#   Drive MtA2 = Te2·Cmax·Sr2 = 10.54·3.9·3.133 = 128.785 N·m; top speed Te2·Cmin·Sr2 =
#   10.54·0.95·3.133 = 31.37 N·m; brake Tb = 153.58 N·m at the disc (DIGEST).
# - No chain pull, tractive or caliper forces: the paper leaves them out (DIGEST "left out" 2);
#   loadcases/cvt_rear_axle_vehicle.yaml derives the loads from the vehicle with the full load path.
# Hubs: the keyed hubs' outer diameter is not in the paper: 56 mm assumed (a kart hub's body for this
#   shaft), bore length the seat's width. With it a key's torque enters the 3D model as the contact of
#   key, keyseat and hub bore (fe_torque auto, frictionless: hub friction 0); `fe_torque: flank` on a key
#   gives the uniform flank pressure instead, the upper bound. The hand calculation does not use it.
name: CVT rear axle (paper shaft 3)
shaft: ../geometry/cvt_rear_axle.yaml
material: AISI 1020 as rolled   # DIN 743 (see the library, `shaftfem materials`): structural-steel class, the paper's
                                # sigma_B 394.72 / sigma_S 294.74 MPa at d_B 16 mm (an unalloyed steel as rolled)
surface: {outer: machined, bore: hot-rolled, keyseat: machined}   # the tube's bore is as rolled, not turned (assumed)
reliability: 0.99
supports:
  - {name: bearing-left,  x: 125, width: 20}
  - {name: bearing-right, x: 755, width: 20, axial: true}
cases:
  acceleration:
    description: full CVT ratio 3.9, a = 3.867 m/s², torque reacted by the right wheel
    loads:
      - {name: wheel-left,  x: 0,   width: 40, force: [-536.25, 0]}
      - {name: wheel-right, x: 880, width: 40, force: [-536.25, 0], torque: -128.785}
      - {name: sprocket,    x: 200, width: 50, hub: {od: 56}, force: [-39.2, 0], torque: 128.785}
      - {name: disc,        x: 680, width: 50, hub: {od: 56}, force: [-29.4, 0]}
  top-speed:
    description: CVT ratio 0.95, no acceleration (the paper's fatigue start state, +31.37 N·m)
    loads:
      - {name: wheel-left,  x: 0,   width: 40, force: [-493.92, 0]}
      - {name: wheel-right, x: 880, width: 40, force: [-493.92, 0], torque: -31.37}
      - {name: sprocket,    x: 200, width: 50, force: [-39.2, 0], torque: 31.37}
      - {name: disc,        x: 680, width: 50, force: [-29.4, 0]}
  braking:
    description: 0.7 g stop, all braking on the rear axle; both wheels on the ground (418.9 N each), the right wheel reacts the whole brake torque (the worst torque path)
    loads:
      - {name: wheel-left,  x: 0,   width: 40, force: [-418.9, 0]}
      - {name: wheel-right, x: 880, width: 40, force: [-418.9, 0], torque: 153.58}
      - {name: sprocket,    x: 200, width: 50, force: [-39.2, 0]}
      - {name: disc,        x: 680, width: 50, force: [-29.4, 0], torque: -153.58}
# Keys: the paper's hand calculation (key shear 2T/(d·b·L), crushing 4T/(d·h·L)) lets ONE key of each
# pair carry the hub's whole torque, so `sharing: 1` here; without it the two keys would share the
# torque as DIN 6892 counts them (2 × 0.75), the default.
keys:
  - {name: sprocket keys, keyseats: [sprocket-a, sprocket-b], standard: DIN 6885 A, width: 4, height: 4, t1: 2.5, material: SS 304, sharing: 1}
  - {name: disc keys,     keyseats: [disc-a, disc-b], standard: DIN 6885 A, width: 4, height: 4, t1: 2.5, material: SS 304, sharing: 1}
fatigue:
  # The paper cycled +31.37 N·m (sprocket) -> -153.58 N·m (disc) with the braking vertical loads held
  # (rotating: false). A rotating axle sees its bending fully reversed every revolution: rotating: true.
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
