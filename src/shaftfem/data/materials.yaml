# shaftfem material library. Stresses and E in MPa, density in kg/m^3 (file units, as in load cases).
# Every value names its source. Elastic constants of plain carbon steels: Shigley's Mechanical
# Engineering Design, 9th ed., Table A-5 (carbon steel: E 207 GPa, nu 0.292, 76.5 kN/m^3 -> 7800 kg/m^3).
# Strengths of carbon steels: Shigley 9th ed., Table A-20 (minimum ASTM values, HR = hot rolled, CD = cold drawn).

# basis: what Sut and Sy are. "minimum": a specified minimum (ASTM); "typical": a handbook's or a
# supplier's typical value, not guaranteed, with the specified minimum under `minimum:` where one is
# known. A verdict that rests on a typical value says so and gives the safety factors on the minimum.

_carbon_steel: &carbon_steel
  E: 207000
  nu: 0.292
  density: 7800

_a20: &a20                      # Shigley 9th ed. Table A-20: "deterministic ASTM minimum tensile and yield strengths"
  <<: *carbon_steel
  basis: minimum

# Cyclic (Ramberg-Osgood K', n') and strain-life (sigma_f', b, eps_f', c) constants: SAE J1099 (the data
# behind Shigley 9th ed. Fig. 6-13 and Table A-23: "1020 HR plate", Sut 441 MPa, E 203 GPa), with K' 772 MPa
# and n' 0.18 as Stephens, Fatemi, Stephens & Fuchs, Metal Fatigue in Engineering, 2nd ed. (2001), Table A.2
# quote them for that steel; SAE 1045 and AISI 4340: Dowling, Mechanical Behavior of Materials, 4th ed.,
# Table 14.1. A heat's constants describe that heat: where the library's strengths are another source's
# minimum values, the cyclic block still belongs to the named condition.
_sae1020hr_cyclic: &sae1020hr_cyclic
  K_prime: 772
  n_prime: 0.18
  sigma_f: 896
  b: -0.12
  eps_f: 0.41
  c: -0.51
  source: "SAE J1099, 1020 hot-rolled plate (Sut 441 MPa): sigma_f', b, eps_f', c as in Shigley 9th ed. Table A-23; K' 772 MPa, n' 0.18 as Stephens et al., Metal Fatigue in Engineering, 2nd ed., Table A.2"

AISI 1020 as rolled:
  <<: *carbon_steel
  Sut: 394.72
  Sy: 294.74
  cyclic: *sae1020hr_cyclic
  basis: typical                # the paper's source's values, above the ASTM minimum
  minimum: {Sut: 380, Sy: 210, source: "Shigley 9th ed. Table A-20, 1020 HR: ASTM minimum strengths"}
  aliases: [AISI 1020, 1020 as rolled]
  # DIN 743: an unalloyed steel as rolled, not quenched and tempered: DIN 743-3's structural-steel
  # class (K1 by DIN 743-2 eqs. (10), (11)); the paper's strengths, at d_B 16 mm.
  din743: {class: structural, sigma_B: 394.72, sigma_S: 294.74, d_B: 16,
           source: "class assumed by shaftfem: unalloyed, as rolled = DIN 743-3's structural steels (Table A.1 class); sigma_B, sigma_S the paper's (Kumar, Mathur, Natu 2020), typical not minimum values, taken at d_B 16 mm (K1 = 1 up to 32 mm for sigma_S, 100 mm for sigma_B: the paper's 19-35 mm tubes)"}
  sources:
    Sut: "Kumar, Mathur, Natu 2020 (its material source for AISI 1020 as rolled; DIGEST, shaft 1)"
    Sy: "Kumar, Mathur, Natu 2020: Syt 294.74 MPa (DIGEST, shaft 1)"
    E: Shigley 9th ed. Table A-5, carbon steel
    nu: Shigley 9th ed. Table A-5, carbon steel
    density: Shigley 9th ed. Table A-5, carbon steel

AISI 1018 HR: {<<: *a20, Sut: 400, Sy: 220, sources: {strengths: Shigley 9th ed. Table A-20}}
AISI 1018 CD: {<<: *a20, Sut: 440, Sy: 370, sources: {strengths: Shigley 9th ed. Table A-20}}
AISI 1020 HR: {<<: *a20, Sut: 380, Sy: 210, cyclic: *sae1020hr_cyclic, sources: {strengths: Shigley 9th ed. Table A-20}}
AISI 1020 CD: {<<: *a20, Sut: 470, Sy: 390, sources: {strengths: Shigley 9th ed. Table A-20}}
AISI 1030 HR: {<<: *a20, Sut: 470, Sy: 260, sources: {strengths: Shigley 9th ed. Table A-20}}
AISI 1030 CD: {<<: *a20, Sut: 520, Sy: 440, sources: {strengths: Shigley 9th ed. Table A-20}}
AISI 1035 HR: {<<: *a20, Sut: 500, Sy: 270, sources: {strengths: Shigley 9th ed. Table A-20}}
AISI 1035 CD: {<<: *a20, Sut: 550, Sy: 460, sources: {strengths: Shigley 9th ed. Table A-20}}
AISI 1040 HR: {<<: *a20, Sut: 520, Sy: 290, sources: {strengths: Shigley 9th ed. Table A-20}}
AISI 1040 CD: {<<: *a20, Sut: 590, Sy: 490, sources: {strengths: Shigley 9th ed. Table A-20}}
AISI 1045 HR:
  <<: *a20
  Sut: 570
  Sy: 310
  cyclic: {K_prime: 1258, n_prime: 0.208, sigma_f: 948, b: -0.092, eps_f: 0.26, c: -0.445,
           source: "Dowling, Mechanical Behavior of Materials, 4th ed., Table 14.1: SAE 1045 hot rolled and normalized (its heat: Su 621, yield 382 MPa, E 202 GPa)"}
  sources: {strengths: Shigley 9th ed. Table A-20}
AISI 1045 CD: {<<: *a20, Sut: 630, Sy: 530, sources: {strengths: Shigley 9th ed. Table A-20}}
AISI 1050 HR: {<<: *a20, Sut: 620, Sy: 340, sources: {strengths: Shigley 9th ed. Table A-20}}
AISI 1050 CD: {<<: *a20, Sut: 690, Sy: 580, sources: {strengths: Shigley 9th ed. Table A-20}}

AISI 4340 aircraft quality:
  E: 207000
  nu: 0.292
  density: 7850
  Sut: 1172
  Sy: 1103
  cyclic: {K_prime: 1655, n_prime: 0.131, sigma_f: 1758, b: -0.0977, eps_f: 2.12, c: -0.774,
           source: "Dowling, Mechanical Behavior of Materials, 4th ed., Table 14.1: AISI 4340 aircraft quality"}
  aliases: [AISI 4340]
  basis: typical                  # one tested heat's values (Dowling), no specified minimum known here
  sources:
    strengths: "Dowling, Mechanical Behavior of Materials, 4th ed., Table 14.1: AISI 4340 aircraft quality, the tested heat's ultimate and 0.2 % yield (typical values of one heat, not minimums)"
    E: Dowling 4th ed. Table 14.1
    nu: Shigley 9th ed. Table A-5, carbon steel
    density: Shigley 9th ed. Table A-5, alloy steel (76.5 kN/m^3 gives 7800; 7850 is the usual alloy-steel value)

SS 304:
  E: 193000
  nu: 0.29
  density: 8000
  Sut: 515
  Sy: 205
  group: stainless steel          # FKM guideline material group (notch support a_G, b_G)
  basis: minimum                  # ASTM A240 annealed minimum strengths
  aliases: [AISI 304, stainless 304]
  sources:
    Sy: "Kumar, Mathur, Natu 2020: key material, Sy 205 MPa (DIGEST, shaft 1 keys); = ASTM A240 annealed minimum"
    Sut: ASTM A240/A240M, type 304 annealed, minimum tensile strength
    E: ASM Handbook Vol. 1, wrought austenitic stainless (193 GPa)
    nu: ASM Handbook Vol. 1, wrought austenitic stainless
    density: ASM Handbook Vol. 1, type 304

Structural Steel (ANSYS):
  E: 200000
  nu: 0.3
  density: 7850
  Sut: 460
  Sy: 250
  sn_preset: ansys-structural-steel
  basis: typical                  # a program's default data, not a specified minimum; none is known here
  aliases: [ANSYS Structural Steel, Structural Steel]
  sources:
    all: "ANSYS Engineering Data default 'Structural Steel' as commonly quoted (E 200 GPa, nu 0.3, 7850 kg/m^3, Sut 460, Sy 250 MPa); the strengths are unverified against the product (FATIGUE-NOTES)"

# ---------------------------------------------------------------- DIN 743-3 steels
# sigma_B, sigma_S: DIN 743-3:2024-07 Annex A (minimum values at the reference diameter d_B), as two
# public implementations transcribe the tables (OttoElle/Shaft-Calculator src/core/data/materials.ts and
# hanslhansl/din743 din743/din743_3.py agree on every value here); they are the minimum strengths of the
# steels' product standards (EN 10025-2, EN 10083-2/-3, EN 10084) for the smallest size range. Sut and Sy
# (the Shigley check) are the same values at d_B: the Shigley check does not reduce them for larger sizes.
# Structural steels' sigma_B holds up to 100 mm (DIN 743-2 eq. (10)); every d_B below is sigma_S's.
_din743_note: &din743_note "DIN 743-3:2024 Annex A as transcribed by OttoElle/Shaft-Calculator and hanslhansl/din743 (they agree); minimum values at d_B"

S235:
  <<: *carbon_steel
  Sut: 360
  Sy: 235
  aliases: [S235JR, "1.0038"]
  din743: {class: structural, sigma_B: 360, sigma_S: 235, d_B: 16, source: *din743_note}
  basis: minimum                 # DIN 743-3 Annex A: minimum values at d_B
  sources: {Sut: "DIN 743-3 Table A.1 (EN 10025-2), sigma_B at d_B", Sy: "DIN 743-3 Table A.1, sigma_S at d_B 16 mm", E: "Shigley 9th ed. Table A-5, carbon steel", nu: "Shigley 9th ed. Table A-5, carbon steel", density: "Shigley 9th ed. Table A-5, carbon steel"}
S355:
  <<: *carbon_steel
  Sut: 470
  Sy: 355
  aliases: [S355J2, "1.0570"]
  din743: {class: structural, sigma_B: 470, sigma_S: 355, d_B: 16, source: *din743_note}
  basis: minimum                 # DIN 743-3 Annex A: minimum values at d_B
  sources: {Sut: "DIN 743-3 Table A.1 (EN 10025-2), sigma_B at d_B", Sy: "DIN 743-3 Table A.1, sigma_S at d_B 16 mm", E: "Shigley 9th ed. Table A-5, carbon steel", nu: "Shigley 9th ed. Table A-5, carbon steel", density: "Shigley 9th ed. Table A-5, carbon steel"}
E335:
  <<: *carbon_steel
  Sut: 570
  Sy: 335
  aliases: ["1.0060"]
  din743: {class: structural, sigma_B: 570, sigma_S: 335, d_B: 16, source: *din743_note}
  basis: minimum                 # DIN 743-3 Annex A: minimum values at d_B
  sources: {Sut: "DIN 743-3 Table A.1 (EN 10025-2), sigma_B at d_B", Sy: "DIN 743-3 Table A.1, sigma_S at d_B 16 mm", E: "Shigley 9th ed. Table A-5, carbon steel", nu: "Shigley 9th ed. Table A-5, carbon steel", density: "Shigley 9th ed. Table A-5, carbon steel"}
C45:
  <<: *carbon_steel
  Sut: 700
  Sy: 490
  aliases: [C45+QT, "1.0503"]
  din743: {class: quenched and tempered, sigma_B: 700, sigma_S: 490, d_B: 16, source: *din743_note}
  basis: minimum                 # DIN 743-3 Annex A: minimum values at d_B
  sources: {Sut: "DIN 743-3 Table A.4 (EN 10083-2 +QT), sigma_B at d_B 16 mm", Sy: "DIN 743-3 Table A.4, sigma_S at d_B 16 mm", E: "Shigley 9th ed. Table A-5, carbon steel", nu: "Shigley 9th ed. Table A-5, carbon steel", density: "Shigley 9th ed. Table A-5, carbon steel"}
C50:
  <<: *carbon_steel
  Sut: 750
  Sy: 520
  aliases: [C50+QT, "1.0540"]
  din743: {class: quenched and tempered, sigma_B: 750, sigma_S: 520, d_B: 16, source: *din743_note}
  basis: minimum                 # DIN 743-3 Annex A: minimum values at d_B
  sources: {Sut: "DIN 743-3 Table A.4 (EN 10083-2 +QT), sigma_B at d_B 16 mm", Sy: "DIN 743-3 Table A.4, sigma_S at d_B 16 mm", E: "Shigley 9th ed. Table A-5, carbon steel", nu: "Shigley 9th ed. Table A-5, carbon steel", density: "Shigley 9th ed. Table A-5, carbon steel"}
34CrMo4:
  <<: *carbon_steel
  Sut: 1000
  Sy: 800
  aliases: [34CrMo4+QT, "1.7220"]
  din743: {class: quenched and tempered, sigma_B: 1000, sigma_S: 800, d_B: 16, source: *din743_note}
  basis: minimum                 # DIN 743-3 Annex A: minimum values at d_B
  sources: {Sut: "DIN 743-3 Table A.4 (EN 10083-3 +QT), sigma_B at d_B 16 mm", Sy: "DIN 743-3 Table A.4, sigma_S at d_B 16 mm", E: "Shigley 9th ed. Table A-5, carbon steel", nu: "Shigley 9th ed. Table A-5, carbon steel", density: "Shigley 9th ed. Table A-5, carbon steel"}
42CrMo4:
  <<: *carbon_steel
  Sut: 1100
  Sy: 900
  aliases: [42CrMo4+QT, "1.7225"]
  din743: {class: quenched and tempered, sigma_B: 1100, sigma_S: 900, d_B: 16, source: *din743_note}
  basis: minimum                 # DIN 743-3 Annex A: minimum values at d_B
  sources: {Sut: "DIN 743-3 Table A.4 (EN 10083-3 +QT), sigma_B at d_B 16 mm", Sy: "DIN 743-3 Table A.4, sigma_S at d_B 16 mm", E: "Shigley 9th ed. Table A-5, carbon steel", nu: "Shigley 9th ed. Table A-5, carbon steel", density: "Shigley 9th ed. Table A-5, carbon steel"}
50CrMo4:
  <<: *carbon_steel
  Sut: 1100
  Sy: 900
  aliases: [50CrMo4+QT, "1.7228"]
  din743: {class: quenched and tempered, sigma_B: 1100, sigma_S: 900, d_B: 16, source: *din743_note}
  basis: minimum                 # DIN 743-3 Annex A: minimum values at d_B
  sources: {Sut: "DIN 743-3 Table A.4 (EN 10083-3 +QT), sigma_B at d_B 16 mm", Sy: "DIN 743-3 Table A.4, sigma_S at d_B 16 mm", E: "Shigley 9th ed. Table A-5, carbon steel", nu: "Shigley 9th ed. Table A-5, carbon steel", density: "Shigley 9th ed. Table A-5, carbon steel"}
34CrNiMo6:
  <<: *carbon_steel
  Sut: 1200
  Sy: 1000
  aliases: [34CrNiMo6+QT, "1.6582"]
  din743: {class: quenched and tempered, sigma_B: 1200, sigma_S: 1000, d_B: 16, source: *din743_note}
  basis: minimum                 # DIN 743-3 Annex A: minimum values at d_B
  sources: {Sut: "DIN 743-3 Table A.4 (EN 10083-3 +QT), sigma_B at d_B 16 mm", Sy: "DIN 743-3 Table A.4, sigma_S at d_B 16 mm", E: "Shigley 9th ed. Table A-5, carbon steel", nu: "Shigley 9th ed. Table A-5, carbon steel", density: "Shigley 9th ed. Table A-5, carbon steel"}
16MnCr5:
  <<: *carbon_steel
  Sut: 1000
  Sy: 695
  aliases: ["1.7131"]
  din743: {class: case hardening, sigma_B: 1000, sigma_S: 695, d_B: 16, source: *din743_note}
  basis: minimum                 # DIN 743-3 Annex A: minimum values at d_B
  sources: {Sut: "DIN 743-3 Table A.3 (EN 10084), core strength blank-hardened, at d_B 16 mm", Sy: "DIN 743-3 Table A.3, at d_B 16 mm", E: "Shigley 9th ed. Table A-5, carbon steel", nu: "Shigley 9th ed. Table A-5, carbon steel", density: "Shigley 9th ed. Table A-5, carbon steel"}
18CrNiMo7-6:
  <<: *carbon_steel
  Sut: 1200
  Sy: 850
  aliases: ["1.6587"]
  din743: {class: case hardening CrNiMo, sigma_B: 1200, sigma_S: 850, d_B: 16, source: *din743_note}
  basis: minimum                 # DIN 743-3 Annex A: minimum values at d_B
  sources: {Sut: "DIN 743-3 Table A.3 (EN 10084), core strength blank-hardened, at d_B 16 mm", Sy: "DIN 743-3 Table A.3, at d_B 16 mm", E: "Shigley 9th ed. Table A-5, carbon steel", nu: "Shigley 9th ed. Table A-5, carbon steel", density: "Shigley 9th ed. Table A-5, carbon steel"}

AISI 4130 normalized:
  E: 205000
  nu: 0.29
  density: 7850
  Sut: 670
  Sy: 435
  aliases: [AISI 4130, "4130", chromoly]
  basis: typical                  # MatWeb's typical values; no specified minimum known here
  # DIN 743: 4130 is EN 10083-3's 25CrMo4 (1.7218), a quenched-and-tempered steel; its K1 curves (DIN 743-2
  # eqs. (12), (14)) fall faster with size than the structural-steel ones: conservative for a normalized tube.
  din743: {class: quenched and tempered, sigma_B: 670, sigma_S: 435, d_B: 16,
           source: "class assumed by shaftfem: 4130 = 25CrMo4 (1.7218), EN 10083-3 quenched-and-tempered steel, whose K1 (DIN 743-2 eqs. (12), (14)) falls faster with size than the structural-steel curves, conservative for the normalized state; sigma_B, sigma_S MatWeb's typical (not minimum) values for normalized 4130, at d_B 16 mm"}
  sources:
    all: "MatWeb, 'AISI 4130 Steel, normalized at 870 C (1600 F)' (asm.matweb.com, bassnum m4130r): Sut 670, Sy 435 MPa, E 205 GPa, nu 0.29, 7.85 g/cc; typical values"
