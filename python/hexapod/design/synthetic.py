"""Cheap synthetic measures with a known optimum, for testing a search or a cluster without the
cost of a working-area evaluation (``custom_measures={"distance": SquaredDistance({...})}``)."""
from __future__ import annotations

import dataclasses
import time
from typing import Mapping

__all__ = ["SquaredDistance"]


@dataclasses.dataclass(frozen=True)
class SquaredDistance:
    """Sum over ``target`` of ((parameter - target) / scale)^2 of the design parameters:
    minimal (0) exactly at ``target``. ``sleep`` seconds of wall time per
    call imitate a slow evaluation (tests of killed workers)."""

    target: Mapping[str, float]
    scale: Mapping[str, float] = dataclasses.field(default_factory=dict)
    sleep: float = 0.0
    needs_evaluation = False

    def __call__(self, model, evaluation, parameters) -> float:
        if self.sleep:
            time.sleep(self.sleep)
        return float(sum(((parameters[k] - v) / self.scale.get(k, 1.0)) ** 2 for k, v in self.target.items()))
