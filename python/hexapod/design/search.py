"""Single-objective search with NLopt's global algorithms, as parallel multi-starts.

Algorithms (NLopt, the ``nlopt`` wheel): ``direct-l`` (GN_DIRECT_L, deterministic), ``direct``
(GN_DIRECT), ``crs2`` (GN_CRS2_LM, controlled random search), ``isres`` (GN_ISRES, evolution
strategy; the only one given the constraints natively) and ``mlsl`` (G_MLSL_LDS with Nelder-Mead
as its local method). The others see constraints as a penalty (``Session.penalised``: the
start design's |score| x 10 per unit of relative violation).

Parallelism: ``starts`` searches run at once, one client thread each, every evaluation a Dask
task; each start has ``evaluations / starts`` of the budget. Start 0 begins at the start design,
the others at scrambled Sobol points (seeded); DIRECT variants ignore a start point, so start i
searches slab i of the box cut along the first parameter. Searches run in the unit box (each
parameter scaled to its bounds). NLopt's seeded algorithms get ``seed + i``: a resumed run retraces
the same designs and finds them in the log.
"""
from __future__ import annotations

import math
import threading
from typing import Optional, Sequence

import numpy as np

from .._core import HexapodError
from ..evaluation import EvaluationSettings
from .families import Family
from .problem import Problem
from .result import DesignResult
from .run import execute, unit_to_design
from .session import Session

__all__ = ["optimize", "ALGORITHMS"]

ALGORITHMS = ("direct-l", "direct", "crs2", "isres", "mlsl")


def _nlopt_code(name: str):
    try:
        import nlopt
    except ImportError:
        raise HexapodError("single-objective search needs NLopt: pip install 'hexapod[design]' (nlopt)") from None
    return nlopt, {"direct-l": nlopt.GN_DIRECT_L, "direct": nlopt.GN_DIRECT, "crs2": nlopt.GN_CRS2_LM,
                   "isres": nlopt.GN_ISRES, "mlsl": nlopt.G_MLSL_LDS}[name]


def optimize(family: Family, objective="volume", constraints: Sequence = (), evaluations: int = 100,
             settings: Optional[EvaluationSettings] = None, algorithm: Optional[str] = None,
             starts: Optional[int] = None, seed: int = 0, task_space=None, custom_measures=None,
             out=None, scheduler: Optional[str] = None, resume: bool = False, progress: bool = True,
             runner=None, population: Optional[int] = None) -> DesignResult:
    """Searches ``family`` for the best design; several objectives give a Pareto search (NSGA-II,
    ``hexapod.design.pareto``). Writes ``out`` (default ``hexapod-out/optimize``): result.json,
    best.toml, records.jsonl; ``resume=True`` continues an interrupted run there."""
    problem = Problem.make(family, objective, constraints, settings, task_space, custom_measures)
    if len(problem.objectives) > 1 or algorithm == "nsga2":
        from .pareto import pareto_search

        if algorithm not in (None, "nsga2"):
            raise HexapodError(f"several objectives need algorithm nsga2 (got {algorithm!r})")
        return pareto_search(problem, evaluations, population=population, seed=seed, out=out, scheduler=scheduler,
                             resume=resume, progress=progress, runner=runner)
    algorithm = algorithm or "direct-l"
    if algorithm not in ALGORITHMS:
        raise HexapodError(f"unknown algorithm {algorithm!r} (known: {', '.join(ALGORITHMS)}, nsga2)")
    _nlopt_code(algorithm)  # fails early without nlopt

    def body(session: Session) -> None:
        k = starts or max(1, len(session.runner.worker_addresses()))
        if k > evaluations:
            k = evaluations
        _multistart(session, algorithm, evaluations, k, seed)

    k_header = starts if starts else "workers"
    return execute("optimize", algorithm, problem, evaluations, body, out=out, scheduler=scheduler, resume=resume,
                   progress=progress, runner=runner, header_extra={"starts": k_header, "seed": seed})


def _start_points(n: int, k: int, seed: int, start_unit: np.ndarray) -> np.ndarray:
    points = [start_unit]
    if k > 1:
        from scipy.stats import qmc

        points += list(qmc.Sobol(n, scramble=True, seed=seed).random(max(2, k))[: k - 1])
    return np.array(points)


def _multistart(session: Session, algorithm: str, budget: int, k: int, seed: int) -> None:
    family = session.problem.family
    n = len(family.parameters)
    span = family.upper - family.lower
    start_unit = np.clip((family.start - family.lower) / span, 0.0, 1.0)
    x0s = _start_points(n, k, seed, start_unit)
    budgets = [budget // k + (1 if i < budget % k else 0) for i in range(k)]
    errors: list = []

    def one(i: int) -> None:
        try:
            _single(session, algorithm, i, k, x0s[i], budgets[i], seed + i)
        except BaseException as error:  # noqa: BLE001 - re-raised in the caller's thread
            errors.append(error)

    threads = [threading.Thread(target=one, args=(i,), name=f"design-start-{i}", daemon=True) for i in range(k)]
    for t in threads:
        t.start()
    try:
        for t in threads:
            t.join()
    except BaseException:  # e.g. Ctrl-C: the other starts stop at their next evaluation
        session.stop()
        raise
    if errors:
        raise errors[0]


def _single(session: Session, algorithm: str, i: int, k: int, x0: np.ndarray, budget: int, seed: int) -> None:
    nlopt, code = _nlopt_code(algorithm)
    problem = session.problem
    n = len(problem.family.parameters)
    lower, upper = np.zeros(n), np.ones(n)
    if algorithm.startswith("direct") and k > 1:  # DIRECT ignores x0: split the box instead
        lower[0], upper[0] = i / k, (i + 1) / k
        x0 = 0.5 * (lower + upper)
    opt = nlopt.opt(code, n)
    opt.set_lower_bounds(lower)
    opt.set_upper_bounds(upper)
    opt.set_maxeval(budget)
    nlopt.srand(seed)
    if algorithm == "mlsl":
        local = nlopt.opt(nlopt.LN_NELDERMEAD, n)
        local.set_xtol_rel(1e-3)
        local.set_maxeval(max(10, budget // 10))
        opt.set_local_optimizer(local)
    last: dict = {}
    used = [0]

    def record_at(u) -> dict:
        key = u.tobytes()
        if key not in last:
            if used[0] >= budget:  # some algorithms (CRS2) overshoot maxeval: the budget is exact here
                raise nlopt.ForcedStop("evaluation budget used")
            used[0] += 1
            last.clear()
            last[key] = session.evaluate(unit_to_design(problem, u))
        return last[key]

    native = algorithm == "isres"
    if native:
        opt.set_min_objective(lambda u, grad: _defined(session, record_at(u)))
        for c in problem.constraints:
            opt.add_inequality_constraint(lambda u, grad, c=c: c.signed(record_at(u)["values"].get(c.measure)), 0.0)
    else:
        opt.set_min_objective(lambda u, grad: session.penalised(record_at(u)))
    try:
        opt.optimize(np.clip(x0, lower, upper))
    except (nlopt.RoundoffLimited, nlopt.ForcedStop):
        pass  # a stop, not a failure: the records hold the best design found


def _defined(session: Session, record: dict) -> float:
    s = session.problem.assess(record).scores[0]
    return s if math.isfinite(s) else session.undefined

