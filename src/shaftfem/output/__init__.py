"""What a check writes: the :class:`~shaftfem.output.results.Result` and its results JSON, the VTU
fields for ParaView, the STL of the shaft, and the number formats every text output shares.

The output side of the files (the input side is :mod:`shaftfem.io`): it sits above the assessment
it serialises, so every stage below passes typed dataclasses in SI units and knows no JSON or mm.
"""
