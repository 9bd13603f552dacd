"""The design study of docs/design/README.md: paper type 1 with its base radius (50) and stroke ratio
(85/45) fixed; the platform radius, the pair angles α, β and the shortest strut length free.

1. The Pareto front working-area volume (max) vs mean κ (min), NSGA-II.
2. The largest working area at mean κ no worse than the paper design's (``kappa<=start``),
   DIRECT-L with two parallel starts.

``python -m hexapod.studies.design_study docs/results/design [--step 3] [--scheduler ADDR]`` writes
``pareto/`` and ``volume/`` (each a full run directory: result.json, best.toml, records.jsonl,
figures), ``pareto_volume_kappa.png`` (both runs' designs in the volume-κ plane) and
``summary.json`` (the best design re-evaluated at step 1 next to the paper design).
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Optional

from ..evaluation import EvaluationSettings, evaluate
from ..geometry_io import preset
from ..design import family_from_geometry, optimize
from ..design.runner import DaskRunner

VARY = {"platform_radius": (15.0, 40.0), "alpha_deg": (0.0, 60.0), "beta_deg": (0.0, 60.0),
        "min_length": (30.0, 60.0)}


def family():
    spec = preset("paper-type1")
    return family_from_geometry(spec, VARY, stroke_ratio=spec.values["max_length"] / spec.values["min_length"])


def run(out, step: float = 3.0, pareto_evaluations: int = 600, search_evaluations: int = 400,
        scheduler: Optional[str] = None, resume: bool = False, progress: bool = True, population: int = 40) -> dict:
    out = Path(out)
    settings = EvaluationSettings(step=step)
    fam = family()
    with DaskRunner(scheduler) as runner:
        front = optimize(fam, ["volume", "kappa"], evaluations=pareto_evaluations, population=population, settings=settings,
                         out=out / "pareto", runner=runner, resume=resume, progress=progress)
        best = optimize(fam, "volume", ["kappa<=start"], evaluations=search_evaluations, algorithm="direct-l",
                        starts=2, settings=settings, out=out / "volume", runner=runner, resume=resume,
                        progress=progress)
    from ..design.plots import plot_all, plot_pareto

    plot_all(front, out / "pareto")
    plot_all(best, out / "volume")
    combined = _combined(front, best)
    plot_pareto(combined, out / "pareto_volume_kappa.png", "volume", "kappa", y_limit=front.start["values"]["kappa"])
    # the paper design and the constrained best at the evaluation's default step 1
    fine = EvaluationSettings(step=1.0)
    paper = evaluate(fam.build(fam.start), fine).summary()
    chosen = _best_feasible(front, best)
    found = evaluate(fam.build(chosen["x"]), fine).summary()
    summary = {
        "step": step, "seconds": {"pareto": front.seconds, "volume": best.seconds},
        "evaluations": {"pareto": len(front.records), "volume": len(best.records)},
        "paper": {"parameters": fam.values(fam.start), f"step {step:g}": front.start["values"],
                  "step 1": {"volume": paper["volume"], "kappa": paper["kappa"]["mean"]}},
        "best": {"parameters": chosen["parameters"], "found_by": chosen["found_by"], f"step {step:g}": chosen["values"],
                 "step 1": {"volume": found["volume"], "kappa": found["kappa"]["mean"]}},
        "pareto_front": [{"parameters": front.records[i]["parameters"], **front.records[i]["values"]}
                         for i in front.pareto],
    }
    (out / "summary.json").write_text(json.dumps(summary, indent=1), encoding="utf-8")
    return summary


def _best_feasible(front, best) -> dict:
    """The largest volume with κ <= the paper design's over both runs' designs."""
    limit = front.start["values"]["kappa"]
    candidates = [dict(r, found_by="nsga2") for r in front.records if r["status"] == "ok"
                  and r["values"]["kappa"] is not None and r["values"]["kappa"] <= limit]
    candidates += [dict(r, found_by="direct-l") for r in best.records if r.get("feasible")]
    return max(candidates, key=lambda r: r["values"]["volume"])


def _combined(front, best):
    import dataclasses

    return dataclasses.replace(front, records=front.records + [dict(r, role="search") for r in best.records[1:]],
                               best=_best_feasible(front, best), kind="both runs", algorithm="nsga2 + direct-l")


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m hexapod.studies.design_study", description=__doc__.split("\n\n")[0])
    p.add_argument("out", nargs="?", default="docs/results/design")
    p.add_argument("--step", type=float, default=3.0)
    p.add_argument("--pareto-evaluations", type=int, default=600)
    p.add_argument("--search-evaluations", type=int, default=400)
    p.add_argument("--population", type=int, default=40)
    p.add_argument("--scheduler", default=None)
    p.add_argument("--resume", action="store_true")
    args = p.parse_args(argv)
    summary = run(args.out, args.step, args.pareto_evaluations, args.search_evaluations, args.scheduler, args.resume,
                  population=args.population)
    print(json.dumps({k: summary[k] for k in ("seconds", "evaluations", "paper", "best")}, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
