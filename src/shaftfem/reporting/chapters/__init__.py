"""The chapters of report.pdf, one module each, written onto a :class:`~shaftfem.reporting.layout.Doc`
from a check's Result: :mod:`~.summary` (1, the first page), :mod:`~.inputs` (2), :mod:`~.results`
(3.1 to 3.4), :mod:`~.fatigue` (3.5) with :mod:`~.din743`, :mod:`~.dynamics` (3.6), :mod:`~.duty`
(3.7), :mod:`~.figure_list` (4, which figures and their captions), :mod:`~.fe` (5, the FE
cross-check), :mod:`~.method` (6, method notes) and :mod:`~.notes` (7, warnings and notes).
:mod:`shaftfem.reporting.pdf` puts them together.
"""
