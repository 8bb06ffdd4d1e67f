"""The typed model: what a load-case file says, validated and in SI units (m, N, N·m, Pa, kg, rad).

The lowest layer: plain frozen dataclasses that every later stage reads, and the input errors.
"""

from shaftfem.model.core import (
    Case,
    CyclicProperties,
    Din743Material,
    Din743Settings,
    Duty,
    DutyEvent,
    FatigueSettings,
    Finish,
    Hub,
    Key,
    Keyseat,
    Load,
    Material,
    Model,
    RequiredFos,
    Segment,
    Shaft,
    SNCurve,
    Support,
)
from shaftfem.model.errors import InputError, InsufficientMemory, OutputError, OutputLocked, Problem

__all__ = [
    "Case",
    "CyclicProperties",
    "Din743Material",
    "Din743Settings",
    "FatigueSettings",
    "Finish",
    "Hub",
    "InputError",
    "InsufficientMemory",
    "Key",
    "Keyseat",
    "Load",
    "Material",
    "Model",
    "OutputError",
    "OutputLocked",
    "Problem",
    "Duty",
    "DutyEvent",
    "RequiredFos",
    "SNCurve",
    "Segment",
    "Shaft",
    "Support",
]
