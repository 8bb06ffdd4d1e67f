# Paper shaft 1: manual-gearbox rear axle, its hand-calculation load cases (DIGEST "Shaft 1").
#
# Assumptions (the paper's figures with positions were lost; see geometry/manual_rear_axle.yaml):
# - wheels at the axle ends (x = 0, 880 mm), bearings 125 mm inboard (the overhang the paper's
#   M = (W/2)·a = 67.03 N·m implies), disc hub at 200 mm, sprocket hub at 645 mm.
# - Vertical loads: each wheel carries half the dynamic rear-axle load:
#   accelerating W_rA/2 = 1072.5/2 = 536.25 N, braking W_rB/2 = 837.8/2 = 418.9 N (DIGEST).
#   Sprocket assembly 4 kg -> 39.2 N, disc assembly 3 kg -> 29.4 N, downward (g = 9.8 m/s², paper).
# - The paper's free-body diagram (reproduced here on purpose): the wheel loads and the component
#   weights act in the SAME sense on the axle resting on its bearings, so the bearing reactions sum
#   to W_r + 7 kg·g (paper: 569.23 + 572.124 = 1141.35 N = 1072.5 + 68.6, DIGEST). Physically the
#   ground pushes the wheels up while the weights pull down, which ADDS the weights' bending to the
#   overhang moment between the bearings (+3.9 N·m, +6 % at the manual axle's sprocket). These files
#   reproduce the hand calculation; the *_vehicle.yaml twins use the physical directions.
# - Torque path: the hand calculation puts the full torque and the full bending moment on the
#   same section, which is only true if ONE wheel reacts the whole torque (inside wheel lifted
#   in a corner, DIGEST "left out" 5). So: drive torque MtA1 = Te1·Pr1·G1·Sr1 = 11·3.35·3.076·1.35
#   = 153.02 N·m enters at the sprocket and leaves at the far (left) wheel; brake torque
#   Tb = 153.58 N·m at the disc is reacted by the right wheel.
# - No chain pull, tractive or caliper forces: the paper leaves them out (DIGEST "left out" 2);
#   loadcases/manual_rear_axle_vehicle.yaml derives the loads from the vehicle instead.
# Hubs: the keyed hubs' outer diameter is not in the paper: 60 mm assumed (a kart hub's body for this
#   shaft), bore length the seat's width. With it a key's torque enters the 3D model as the contact of
#   key, keyseat and hub bore (fe_torque auto, frictionless: hub friction 0); `fe_torque: flank` on a key
#   gives the uniform flank pressure instead, the upper bound. The hand calculation does not use it.
name: Manual-gearbox rear axle (paper shaft 1)
shaft: ../geometry/manual_rear_axle.yaml
material: AISI 1020 as rolled   # DIN 743 (see the library, `shaftfem materials`): structural-steel class, the paper's
                                # sigma_B 394.72 / sigma_S 294.74 MPa at d_B 16 mm (an unalloyed steel as rolled)
surface: {outer: machined, bore: hot-rolled, keyseat: machined}   # the tube's bore is as rolled, not turned (assumed)
reliability: 0.99
supports:
  - {name: bearing-left,  x: 125, width: 20, axial: true}
  - {name: bearing-right, x: 755, width: 20}
cases:
  acceleration:
    description: first gear, a = 3.867 m/s² (paper), full torque through the left wheel
    loads:
      - {name: wheel-left,  x: 0,   width: 40, force: [-536.25, 0], torque: -153.02}
      - {name: wheel-right, x: 880, width: 40, force: [-536.25, 0]}
      - {name: disc,        x: 200, width: 50, hub: {od: 60}, force: [-29.4, 0]}
      - {name: sprocket,    x: 645, width: 50, hub: {od: 60}, force: [-39.2, 0], torque: 153.02}
  braking:
    description: 0.7 g stop, all braking on the rear axle, brake torque reacted by the right wheel
    loads:
      - {name: wheel-left,  x: 0,   width: 40, force: [-418.9, 0]}
      - {name: wheel-right, x: 880, width: 40, force: [-418.9, 0], torque: 153.58}
      - {name: disc,        x: 200, width: 50, force: [-29.4, 0], torque: -153.58}
      - {name: sprocket,    x: 645, width: 50, force: [-39.2, 0]}
  fifth-gear:
    description: >-
      the paper's fatigue end state: 5th gear torque Te1·Pr1·G5·Sr1 = 11·3.35·1.038·1.35 = 51.64 N·m,
      with the acceleration case's vertical loads held, as the paper's ANSYS run did
    loads:
      - {name: wheel-left,  x: 0,   width: 40, force: [-536.25, 0], torque: -51.64}
      - {name: wheel-right, x: 880, width: 40, force: [-536.25, 0]}
      - {name: disc,        x: 200, width: 50, force: [-29.4, 0]}
      - {name: sprocket,    x: 645, width: 50, force: [-39.2, 0], torque: 51.64}
# Keys: the paper's hand calculation (key shear 2T/(d·b·L), crushing 4T/(d·h·L)) lets ONE key of each
# pair carry the hub's whole torque, so `sharing: 1` here; without it the two keys would share the
# torque as DIN 6892 counts them (2 × 0.75), the default.
keys:
  - {name: sprocket keys, keyseats: [sprocket-a, sprocket-b], standard: DIN 6885 A, width: 4, height: 4, t1: 2.5, material: SS 304, sharing: 1}
  - {name: disc keys,     keyseats: [disc-a, disc-b], standard: DIN 6885 A, width: 4, height: 4, t1: 2.5, material: SS 304, sharing: 1}
fatigue:
  # The paper cycled the torque 153 -> 51.64 N·m (1st -> 5th gear) with bending held (rotating: false).
  # A rotating axle sees its bending fully reversed every revolution: rotating: true is the physical case.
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
