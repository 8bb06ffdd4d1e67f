"""Files and formats at the edges: the YAML load case and its reader (key paths, units by pint, the
material library, S-N presets, tube catalogue, vehicle and duty sections), the results JSON, VTU
and STL writers, number formats and output sets published whole. Only this layer knows YAML, JSON
and mm; everything it hands on is typed and in SI.
"""
