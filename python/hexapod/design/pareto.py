"""Multi-objective search: NSGA-II from pymoo (``pymoo.algorithms.moo.nsga2.NSGA2``), driven by
its ask-and-tell interface so that each generation is one parallel batch of Dask tasks.

The objectives are minimised as scores (a maximised measure negated); constraints are pymoo
inequality constraints ``G <= 0`` in relative units, plus one that marks designs whose objectives
are undefined (an empty working area for κ). The result's ``pareto`` lists the feasible
non-dominated designs of every generation. ``population`` designs per generation,
``evaluations // population`` generations (so at most ``evaluations`` evaluations); the run is
seeded, and a resumed run asks for the same designs.
"""
from __future__ import annotations

from typing import Optional

import numpy as np

from .._core import HexapodError
from .problem import Problem
from .result import DesignResult
from .run import execute, unit_to_design
from .session import Session

__all__ = ["pareto_search"]


def pareto_search(problem: Problem, evaluations: int, population: Optional[int] = None, seed: int = 0, out=None,
                  scheduler: Optional[str] = None, resume: bool = False, progress: bool = True,
                  runner=None) -> DesignResult:
    try:
        from pymoo.algorithms.moo.nsga2 import NSGA2
    except ImportError:
        raise HexapodError("a Pareto search needs pymoo: pip install 'hexapod[design]' (pymoo)") from None
    pop = population or max(8, min(40, evaluations // 5))
    if pop < 2 or evaluations < pop:
        raise HexapodError(f"NSGA-II needs population >= 2 and evaluations >= population "
                           f"(got population {pop}, evaluations {evaluations})")
    generations = evaluations // pop

    def body(session: Session) -> None:
        from pymoo.core.evaluator import Evaluator
        from pymoo.core.problem import Problem as PymooProblem
        from pymoo.problems.static import StaticProblem

        p = session.problem
        n, m, k = len(p.family.parameters), len(p.objectives), len(p.constraints) + 1
        space = PymooProblem(n_var=n, n_obj=m, n_ieq_constr=k, xl=np.zeros(n), xu=np.ones(n))
        algorithm = NSGA2(pop_size=pop)
        algorithm.setup(space, termination=("n_gen", generations), seed=seed, verbose=False)
        start_scores = np.array(p.assess(session.history[0]).scores)
        worst = np.where(np.isfinite(start_scores), start_scores, 0.0) + 10 * np.maximum(
            np.abs(np.nan_to_num(start_scores)), 1.0)
        while algorithm.has_next():
            batch = algorithm.ask()
            U = batch.get("X")
            records = session.evaluate_batch([unit_to_design(p, u) for u in U])
            F = np.empty((len(U), m))
            G = np.empty((len(U), k))
            for j, r in enumerate(records):
                a = p.assess(r)
                s = np.array(a.scores)
                F[j] = np.where(np.isfinite(s), s, worst)
                G[j, :-1] = [c.signed(r["values"].get(c.measure)) for c in p.constraints]
                G[j, -1] = 0.0 if np.isfinite(s).all() else 1.0
            Evaluator().eval(StaticProblem(space, F=F, G=G), batch)
            algorithm.tell(infills=batch)

    return execute("optimize", "nsga2", problem, generations * pop, body, out=out, scheduler=scheduler,
                   resume=resume, progress=progress, runner=runner,
                   header_extra={"population": pop, "seed": seed})

