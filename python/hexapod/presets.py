"""Named geometries. Later work adds more presets here (e.g. the trajectory A/B platform)."""

from __future__ import annotations

from typing import Callable, Dict, Union

import numpy as np

from ._core import GuidewayHexapod, HexapodError, StewartPlatform, division_point_hexapod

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


#: Dietmaier (1998): a general 6-6 platform with 40 real assembly modes for DIETMAIER_LENGTHS.
DIETMAIER_BASE = [[0, 0, 0], [1.107915, 0, 0], [0.549094, 0.756063, 0], [0.735077, -0.223935, 0.525991],
                  [0.514188, -0.526063, -0.368418], [0.590473, 0.094733, -0.205018]]
DIETMAIER_PLATFORM = [[0, 0, 0], [0.542805, 0, 0], [0.956919, -0.528915, 0], [0.665885, -0.353482, 1.402538],
                      [0.478359, 1.158742, 0.107672], [-0.137087, -0.235121, 0.353913]]
DIETMAIER_LENGTHS = [1, 0.645275, 1.086284, 1.503439, 1.281933, 0.771071]


def dietmaier_platform() -> StewartPlatform:
    """Dietmaier's 1998 platform (non-planar anchors); its stroke [0, 10] does not limit anything."""
    return StewartPlatform(np.array(DIETMAIER_BASE, float), np.array(DIETMAIER_PLATFORM, float),
                           min_length=0.0, max_length=10.0)


PRESETS: Dict[str, Callable[[], Model]] = {
    "paper-type1": StewartPlatform.paper_type1,
    "paper-type2": GuidewayHexapod.paper_type2,
    "industrial": industrial_hexapod,
    "dietmaier": dietmaier_platform,
    "division-point": division_point_hexapod,  # the trajectory A/B platform (docs/tracking)
}


def preset(name: str) -> Model:
    """A preset geometry by name (see ``PRESETS``)."""
    try:
        return PRESETS[name]()
    except KeyError:
        raise HexapodError(f"unknown preset {name!r}; known presets: {', '.join(sorted(PRESETS))}") from None
