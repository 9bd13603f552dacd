"""Named geometries: the paper's presets, the reference platforms of C++ ``presets.hpp`` and the
trajectory A/B platform, by the names the CLI takes."""

from __future__ import annotations

from typing import Callable, Dict, Union

from ._core import (GuidewayHexapod, HexapodError, StewartPlatform, dietmaier_lengths, dietmaier_platform,
                    division_point_hexapod, industrial_hexapod)

Model = Union[StewartPlatform, GuidewayHexapod]


#: Dietmaier's lengths (40 real assembly modes of dietmaier_platform()).
DIETMAIER_LENGTHS = dietmaier_lengths().tolist()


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
