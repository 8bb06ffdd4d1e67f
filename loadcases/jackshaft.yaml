# Paper shaft 2: CVT jackshaft (DIGEST "Shaft 2").
#
# Assumptions:
# - Bearings at both ends (x = 0 and 200 mm): the paper's Mb2 = W·L/4 over the full 200 mm length.
#   The left one is the CVT's own output bearing (paper: "the CVT ... provides bearing reaction Ra").
# - The CVT (6.35 kg) hangs on its own mount: its weight is not carried by the jackshaft between the
#   bearings, as in the paper's hand calculation. It delivers the torque through its keys at x = 20 mm.
# - Driver sprocket (2 kg est. -> 19.6 N with g = 9.8) at mid-span, taking the torque out.
#   Mt2 = Te2·Cmax = 10.54·3.9 = 41.106 N·m; at top speed Te2·Cmin = 10.54·0.95 = 10.01 N·m
#   (the paper's fatigue run: 41.106 -> 10 N·m).
# - No chain pull (the paper leaves it out; loadcases/jackshaft_vehicle.yaml adds it).
# Hubs: the keyed hubs' outer diameter is not in the paper: 40 mm assumed (a kart hub's body for this
#   shaft), bore length the seat's width. With it a key's torque enters the 3D model as the contact of
#   key, keyseat and hub bore (fe_torque auto, frictionless: hub friction 0); `fe_torque: flank` on a key
#   gives the uniform flank pressure instead, the upper bound. The hand calculation does not use it.
name: CVT jackshaft (paper shaft 2)
shaft: ../geometry/jackshaft.yaml
material: AISI 1020 as rolled   # DIN 743 (see the library, `shaftfem materials`): structural-steel class, the paper's
                                # sigma_B 394.72 / sigma_S 294.74 MPa at d_B 16 mm (an unalloyed steel as rolled)
surface: {outer: machined, bore: hot-rolled, keyseat: machined}   # the tube's bore is as rolled, not turned (assumed)
reliability: 0.99
supports:
  - {name: bearing-left,  x: 0,   width: 10, axial: true}
  - {name: bearing-right, x: 200, width: 10}
cases:
  acceleration:
    description: full CVT ratio 3.9 at 5000 rpm peak torque
    loads:
      - {name: cvt,      x: 20,  width: 40, hub: {od: 40}, torque: 41.106}
      - {name: sprocket, x: 100, width: 30, hub: {od: 40}, force: [-19.6, 0], torque: -41.106}
  top-speed:
    description: CVT ratio 0.95
    loads:
      - {name: cvt,      x: 20,  width: 40, torque: 10.013}
      - {name: sprocket, x: 100, width: 30, force: [-19.6, 0], torque: -10.013}
# Keys: the paper's hand calculation (key shear 2T/(d·b·L), crushing 4T/(d·h·L)) lets ONE key of each
# pair carry the hub's whole torque, so `sharing: 1` here; without it the two keys would share the
# torque as DIN 6892 counts them (2 × 0.75), the default.
keys:
  - {name: cvt keys,      keyseats: [cvt-a, cvt-b],           height: "3/32 in", material: SS 304, sharing: 1}
  - {name: sprocket keys, keyseats: [sprocket-a, sprocket-b], height: "3/32 in", material: SS 304, sharing: 1}
fatigue:
  cycle: all                     # the worst cycle over every case and every pair of cases
                                  # (the paper's runs cycled [acceleration, top-speed] only)
  rotating: true
  criterion: goodman
  standards: [shigley, din743]   # both reported; Shigley (the first) governs the verdict. DIN 743-1
                                 # case 2 (din743: {case: 2}, the default)
  design_life: 1.0e6
required_fos: {static: 1.5, fatigue: 1.5, key: 1.5}
