"""The assessment: every check of one model, stage by stage, and the verdict.

Static checks (gross and net section, FE local, the ligament), the key checks, fatigue (closed form
per section and FE per surface node, with notch support and the local strain approach), DIN 743
beside Shigley, duty blocks (rainflow, Miner), the strength basis, and :mod:`~shaftfem.assess.pipeline`
that runs them in order into an :class:`~shaftfem.assess.pipeline.Assessment`. SI units throughout.
"""
