"""Former home of ``KinematicMetricsBatch``, the metrics of N poses.

One type now holds the metrics of one pose and of N poses: ``hexapod.KinematicMetrics`` (fields are
floats for one pose, arrays with N rows for N poses; ``shape`` is ``()`` or ``(N,)``). The old name
is kept as an alias of it (deprecated: use ``KinematicMetrics``), so ``isinstance(m,
KinematicMetricsBatch)`` and ``m["sigma_min"]`` keep working.
"""

from ._core import KinematicMetrics

KinematicMetricsBatch = KinematicMetrics  #: deprecated alias of KinematicMetrics

FIELDS = ("singular_values", "condition_number", "sigma_min", "sigma_max", "manipulability")

__all__ = ["KinematicMetrics", "KinematicMetricsBatch", "FIELDS"]
