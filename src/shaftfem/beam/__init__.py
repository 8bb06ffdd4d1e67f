"""The shaft as a beam: bearing reactions, internal forces and deflection per case (Euler-Bernoulli,
stepped EI), closed-form section stresses along x, critical speeds and bearing slopes. SI units.
"""
