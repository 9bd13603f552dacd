"""The frame every design run shares (search, Pareto search, sweep): connect to or start the Dask
cluster, open (or resume) the record log in the output directory, evaluate the start design,
resolve ``start`` constraint limits, run the algorithm's body, and write the result files.
"""
from __future__ import annotations

from pathlib import Path
from typing import Callable, Optional

from .._core import HexapodError
from .problem import Problem
from .records import RecordLog
from .result import DesignResult, best_record, pareto_indices
from .runner import DaskRunner
from .session import Session

__all__ = ["execute", "DEFAULT_OUT"]

#: Where runs write when no directory is given (the CLI's convention: ./hexapod-out/).
DEFAULT_OUT = Path("hexapod-out")


def execute(kind: str, algorithm: str, problem: Problem, budget: int, body: Callable[[Session], None],
            out=None, scheduler: Optional[str] = None, resume: bool = False, progress: bool = True,
            runner: Optional[DaskRunner] = None, header_extra: Optional[dict] = None,
            overwrite: bool = False) -> DesignResult:
    """Runs ``body(session)`` (which asks the session for evaluations) and returns the result,
    written to ``out`` (result.json, best.toml, records.jsonl, run.json). ``runner``: a started
    DaskRunner is used as it is (several runs may share one); an unstarted one (or None: a local
    cluster, or ``scheduler``) is started after the output directory was checked, and closed."""
    if budget < 1:
        raise HexapodError(f"evaluations must be >= 1 (got {budget})")
    out = Path(out) if out is not None else DEFAULT_OUT / kind
    # what the records depend on; not the budget: a resumed run may ask for more (the seeded
    # algorithms retrace their first designs, so the old records are reused)
    header = dict(problem.header(), kind=kind, algorithm=algorithm, **(header_extra or {}))
    log = RecordLog(out, header, resume=resume, overwrite=overwrite)
    runner = runner or DaskRunner(scheduler)
    own_runner = runner.client is None  # started (and closed) here unless the caller did
    try:
        if own_runner:
            runner.start()
        session = Session(problem, runner, log, budget + 1, progress, f"{kind} ({algorithm})")
        try:
            start = session.evaluate(problem.family.start, role="start")
            if start["status"] != "ok":
                raise HexapodError(f"the start design could not be evaluated ({start['status']}: "
                                   f"{start.get('error', '')})")
            if problem.needs_start:
                problem = problem.resolved(start["values"])
                session.problem = problem
                session.history[0].update(_reassess(problem, start))
            session.set_start(start)
            body(session)
        except BaseException:
            session.close(finished=False)
            raise
        session.close()
        records = session.history
        result = DesignResult(kind=kind, algorithm=algorithm, problem=problem, records=records, start=records[0],
                              best=best_record(problem, records), scheduler=runner.scheduler_address,
                              workers=runner.worker_addresses(), budget=budget, seconds=session.elapsed,
                              pareto=pareto_indices(problem, records) if len(problem.objectives) > 1 else [])
    finally:
        log.close()
        if own_runner:
            runner.close()
    result.write(out)
    return result


def _reassess(problem: Problem, record: dict) -> dict:
    a = problem.assess(record)
    return {"violation": a.violation, "feasible": a.feasible}


def unit_to_design(problem: Problem, u):
    """Maps points of the unit box to the family's bounds."""
    import numpy as np

    f = problem.family
    return f.lower + np.asarray(u, dtype=float) * (f.upper - f.lower)

