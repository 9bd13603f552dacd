"""Named geometries. Later work adds more presets here (e.g. the trajectory A/B platform)."""

from __future__ import annotations

from typing import Callable, Dict, Union

import numpy as np

from ._core import GuidewayHexapod, HexapodError, StewartPlatform

Model = Union[StewartPlatform, GuidewayHexapod]


def industrial_hexapod() -> StewartPlatform:
    """Semi-regular planar industrial hexapod: base joints at radius 0.5 at -15, 15, 105, 135, 225, 255 deg,
    platform joints at radius 0.3 at -45, 45, 75, 165, 195, 285 deg; leg i joins base i to platform i.
    Home pose z = 0.5. The stroke [0.3, 0.9] is our choice (the source gives none)."""
    base_deg = np.array([-15.0, 15.0, 105.0, 135.0, 225.0, 255.0])
    platform_deg = np.array([-45.0, 45.0, 75.0, 165.0, 195.0, 285.0])

    def ring(radius, degrees):
        a = np.radians(degrees)
        return np.column_stack([radius * np.cos(a), radius * np.sin(a), np.zeros(6)])

    return StewartPlatform(ring(0.5, base_deg), ring(0.3, platform_deg), min_length=0.3, max_length=0.9)


PRESETS: Dict[str, Callable[[], Model]] = {
    "paper-type1": StewartPlatform.paper_type1,
    "paper-type2": GuidewayHexapod.paper_type2,
    "industrial": industrial_hexapod,
}


def preset(name: str) -> Model:
    """A preset geometry by name (see ``PRESETS``)."""
    try:
        return PRESETS[name]()
    except KeyError:
        raise HexapodError(f"unknown preset {name!r}; known presets: {', '.join(sorted(PRESETS))}") from None
