"""Design optimisation: search a hexapod family's parameters for the best geometry, or sweep them,
with every evaluation a Dask task (a local cluster by default, an existing one by address).

>>> from hexapod.design import family_from_geometry, optimize
>>> from hexapod.evaluation import EvaluationSettings
>>> from hexapod.geometry_io import preset
>>> family = family_from_geometry(preset("paper-type1"), {"platform_radius": (15, 35), "alpha_deg": (0, 60)})
>>> result = optimize(family, "volume", ["kappa<=start"], evaluations=100, settings=EvaluationSettings(step=4))
>>> result.best_value, result.best_geometry   # also hexapod-out/optimize/{result.json, best.toml}

docs/design/README.md describes the families, measures, algorithms, files and failure handling.
"""
from .families import DEFAULT_VARY, Family, FunctionFamily, Parameter, ParameterFamily, family_from_geometry
from .objectives import MEASURES, Constraint, Objective, TaskSpace, parse_constraint
from .problem import Problem
from .records import RecordLog, read_records
from .result import DesignResult
from .runner import DaskRunner, RunTimeout
from .search import ALGORITHMS, optimize
from .sweep import METHODS, sweep

__all__ = ["Family", "ParameterFamily", "FunctionFamily", "Parameter", "family_from_geometry", "DEFAULT_VARY",
           "MEASURES", "Objective", "Constraint", "TaskSpace", "parse_constraint", "Problem", "RecordLog",
           "read_records", "DesignResult", "DaskRunner", "RunTimeout", "optimize", "sweep", "ALGORITHMS", "METHODS"]
