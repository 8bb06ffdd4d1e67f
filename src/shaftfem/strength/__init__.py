"""Strength of materials formulas, each with its source: S-N curves and Marin factors (Shigley),
Miner's rules, notch factors (Peterson) and notch sensitivity, FKM support factors, mean-stress
criteria, section properties, strain-life and notch rules, DIN 6885-1 keys, DIN 743. SI units.
"""
