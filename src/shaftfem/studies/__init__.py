"""Studies over many designs: the lightest section that meets the safety factors (size), designs
side by side (compare), every combination of varied inputs on Dask (sweep), and one FE solve for
several key-load variants (keyload).
"""
