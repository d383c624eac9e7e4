"""Axis labels from a column's declared unit and description, shared by the plot scripts.

A label is the description's first phrase and the unit in the scale the values call for:
"peak compressive normal force (N)", "peak distance e of the tube centre from the hole's
centre (µm)", never the raw column name or "um".
"""
import re

import numpy as np

# Units shown in a smaller SI scale when the values are small, largest first.
_SCALED = {"m": [(1.0, "m"), (1e-3, "mm"), (1e-6, "µm"), (1e-9, "nm")],
           "s": [(1.0, "s"), (1e-3, "ms"), (1e-6, "µs")],
           "m/s": [(1.0, "m/s"), (1e-3, "mm/s")],
           "m3/s": [(1.0, "m³/s"), (1e-9, "mm³/s")]}
_PRETTY = {"m2/Hz": "m²/Hz", "N2/Hz": "N²/Hz", "m3/s": "m³/s", "N s": "N·s", "1/s": "1/s", "1/Pa": "1/Pa"}


# A key's unit suffix (clearance_m, K_N_per_m, viscosity_Pa_s): dropped from a name shown as words.
_UNIT_SUFFIX = re.compile(r"_(N_per_m|s_per_m|m_per_s|Pa_s|m3_per_s|N2_per_Hz|kg_per_m3|kg_per_m|m|N|Hz|s|W|Pa|deg|kg)$")


def words(column: str) -> str:
    return _UNIT_SUFFIX.sub("", column).replace("_", " ")


def phrase(description: str, column: str) -> str:
    """The description up to its first clause (':', ';', ' (', ', '); a swept parameter (or a
    column without one) by its name in words."""
    if not description or description.startswith("swept parameter"):
        return words(column)
    return re.split(r":|;| \(|, ", description, maxsplit=1)[0].strip() or words(column)


def scale(unit: str, values) -> tuple[float, str]:
    """(factor, unit text) so that values / factor read well: a length of 1e-4 m in µm."""
    finite = np.abs(np.asarray(values, dtype=float))
    finite = finite[np.isfinite(finite) & (finite > 0)]
    if unit in _SCALED and finite.size:
        top = finite.max()
        for factor, text in _SCALED[unit]:
            if top >= factor:
                return factor, text
        return _SCALED[unit][-1]
    return 1.0, "" if unit in ("", "1") else _PRETTY.get(unit, unit)


def label(column: str, unit: str, description: str, values) -> tuple[str, float]:
    """(axis label, factor to divide the values by)."""
    factor, text = scale(unit, values)
    return (f"{phrase(description, column)} ({text})" if text else phrase(description, column)), factor
