"""Plain sweeps of a design space: a full grid, a Latin hypercube or a scrambled Sobol sequence
(``scipy.stats.qmc``), all designs sent at once as Dask tasks. The result's best design is the
best feasible one on the first objective; with several objectives it also lists the Pareto front.
"""
from __future__ import annotations

import math
from typing import Optional, Sequence

import numpy as np

from .._core import HexapodError
from ..evaluation import EvaluationSettings
from .families import Family
from .problem import Problem
from .result import DesignResult
from .run import execute, unit_to_design

__all__ = ["sweep", "sample_unit", "METHODS"]

METHODS = ("grid", "lhs", "sobol")


def sample_unit(method: str, n_params: int, evaluations: int, seed: int = 0) -> np.ndarray:
    """Points of the unit box: ``grid`` takes floor(evaluations^(1/d)) >= 2 values per parameter
    (endpoints included, so possibly fewer points than asked); ``lhs`` / ``sobol`` exactly
    ``evaluations`` seeded points."""
    if method not in METHODS:
        raise HexapodError(f"unknown sweep method {method!r} (known: {', '.join(METHODS)})")
    if evaluations < 1:
        raise HexapodError(f"evaluations must be >= 1 (got {evaluations})")
    if method == "grid":
        per_axis = max(2, int(math.floor(evaluations ** (1.0 / n_params) + 1e-9)))
        axes = [np.linspace(0.0, 1.0, per_axis)] * n_params
        return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, n_params)
    from scipy.stats import qmc

    if method == "lhs":
        return qmc.LatinHypercube(d=n_params, seed=seed).random(evaluations)
    sobol = qmc.Sobol(d=n_params, scramble=True, seed=seed)
    m = int(math.ceil(math.log2(max(evaluations, 1))))
    return sobol.random_base2(m)[:evaluations]  # a prefix of a balanced 2^m set


def sweep(family: Family, objectives="volume", constraints: Sequence = (), evaluations: int = 64,
          method: str = "sobol", settings: Optional[EvaluationSettings] = None, seed: int = 0, task_space=None,
          custom_measures=None, out=None, scheduler: Optional[str] = None, resume: bool = False,
          progress: bool = True, runner=None) -> DesignResult:
    """Evaluates the designs of a grid / LHS / Sobol sweep of ``family``; writes ``out`` (default
    ``hexapod-out/sweep``) like ``optimize``."""
    problem = Problem.make(family, objectives, constraints, settings, task_space, custom_measures)
    units = sample_unit(method, len(family.parameters), evaluations, seed)

    def body(session) -> None:
        session.evaluate_batch([unit_to_design(problem, u) for u in units])

    return execute("sweep", method, problem, len(units), body, out=out, scheduler=scheduler, resume=resume,
                   progress=progress, runner=runner, header_extra={"seed": seed})
