"""Named geometries: the one registry of presets, by the names the CLI takes.

``preset(name)`` gives the C++ model; ``hexapod.geometry_io.preset(name)`` gives the same geometry
as a file description (the paper's two in the parameter form of TABLE I, the others in the general
form) and builds exactly the same model. Presets are the geometries as published: assumptions of a
study (e.g. the kinematic evaluation's strut diameter, ``EvaluationSettings.assumed_strut_diameter``)
belong to the study's settings, not to the preset.
"""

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

#: Presets that are the paper's parametrisation (TABLE I) with every parameter at its default:
#: geometry_io describes them in the parameter form ({"type": ..., "parameters": {}}).
PARAMETER_FORM: Dict[str, str] = {"paper-type1": "stewart", "paper-type2": "guideway"}


def preset_names() -> list:
    """Every preset name, sorted."""
    return sorted(PRESETS)


def preset(name: str) -> Model:
    """A preset geometry by name (see ``PRESETS``)."""
    try:
        return PRESETS[name]()
    except KeyError:
        raise HexapodError(f"unknown preset {name!r} (known: {', '.join(preset_names())})") from None
