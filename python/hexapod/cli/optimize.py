"""``hexapod optimize``: search a design family (NLopt global algorithms, NSGA-II for several
objectives), every evaluation a Dask task; writes DIR/best.toml and DIR/result.json."""

from __future__ import annotations


def register(subparsers) -> None:
    from . import design_args

    p = subparsers.add_parser(
        "optimize", help="design optimisation: search a family of geometries on a Dask cluster",
        description="Searches the design parameters of GEOMETRY's family for the best working-area measure "
                    "(docs/design/README.md). Writes OUT/best.toml (loadable by every command), OUT/result.json "
                    "(summary and every evaluation), OUT/records.jsonl (written as evaluations finish; "
                    "--resume continues from it) and figures.")
    design_args.add_arguments(p, "optimize")
    g = p.add_argument_group("search")
    g.add_argument("--algorithm", default=None, choices=["direct-l", "direct", "crs2", "isres", "mlsl", "nsga2"],
                   help="default direct-l for one objective, nsga2 for several")
    g.add_argument("--starts", type=int, default=None,
                   help="parallel searches (default: one per worker); the budget is shared")
    g.add_argument("--population", type=int, default=None, help="NSGA-II population (default evaluations/5, 8..40)")
    p.set_defaults(func=run)


def run(args) -> int:
    from ..design import optimize
    from . import design_args

    family, problem, runner = design_args.build(args)
    try:
        result = optimize(family, problem["objectives"], problem["constraints"], args.evaluations,
                          settings=problem["settings"], algorithm=args.algorithm, starts=args.starts, seed=args.seed,
                          task_space=problem["task_space"], out=args.out, resume=args.resume,
                          progress=not args.quiet, runner=runner, population=args.population)
    except KeyboardInterrupt:
        return design_args.interrupted(args)
    finally:
        runner.close()
    return design_args.report(result, args)
