"""The metrics of N poses (or N Jacobians): ``model.metrics(poses)`` and ``kinematic_metrics(J)``
with a batch argument.

It has the attributes of ``KinematicMetrics`` (the result for one pose), each an array with one
entry per pose, so that code reading ``m.condition_number`` works for one pose and for N. Poses
without an answer (a singular or unreachable Jacobian) hold NaN. ``m["condition_number"]`` (the
former dict result) still works.
"""

from __future__ import annotations

import dataclasses
from typing import Iterator

import numpy as np

FIELDS = ("singular_values", "condition_number", "sigma_min", "sigma_max", "manipulability")


@dataclasses.dataclass(frozen=True, eq=False)
class KinematicMetricsBatch:
    singular_values: np.ndarray  #: (N, 6), descending
    condition_number: np.ndarray  #: (N,)
    sigma_min: np.ndarray  #: (N,)
    sigma_max: np.ndarray  #: (N,)
    manipulability: np.ndarray  #: (N,) |det J|

    def __len__(self) -> int:
        return len(self.condition_number)

    def __getitem__(self, key: str) -> np.ndarray:
        """``batch["sigma_min"]``: the field as an array (the former dict result's access)."""
        if key not in FIELDS:
            raise KeyError(f"{key!r} (fields: {', '.join(FIELDS)})")
        return getattr(self, key)

    def keys(self) -> Iterator[str]:
        return iter(FIELDS)

    def __iter__(self) -> Iterator[str]:  # as the dict did: dict(batch) and ** work
        return iter(FIELDS)

    def __repr__(self) -> str:
        with np.printoptions(precision=4, threshold=6, edgeitems=2):
            return (f"KinematicMetricsBatch(n={len(self)}, condition_number={self.condition_number!r}, "
                    f"sigma_min={self.sigma_min!r}, manipulability={self.manipulability!r})")
