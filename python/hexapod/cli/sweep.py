"""``hexapod sweep``: evaluate a grid, Latin hypercube or Sobol sample of a design family as Dask
tasks; writes DIR/result.json (and DIR/best.toml, the best feasible design) like ``optimize``."""

from __future__ import annotations


def register(subparsers) -> None:
    from . import design_args

    p = subparsers.add_parser(
        "sweep", help="design sweep: grid / Latin hypercube / Sobol sample of a family of geometries",
        description="Evaluates a sample of GEOMETRY's design family (docs/design/README.md) on a Dask cluster; "
                    "the same files as hexapod optimize.")
    design_args.add_arguments(p, "sweep")
    p.add_argument("--method", default="sobol", choices=["grid", "lhs", "sobol"],
                   help="grid: floor(N^(1/d)) values per parameter; lhs / sobol: N seeded points (default sobol)")
    p.set_defaults(func=run)


def run(args) -> int:
    from ..design import sweep
    from . import design_args

    family, problem, runner = design_args.build(args)
    try:
        result = sweep(family, problem["objectives"], problem["constraints"], args.evaluations, method=args.method,
                       settings=problem["settings"], seed=args.seed, task_space=problem["task_space"], out=args.out,
                       resume=args.resume, progress=not args.quiet, runner=runner)
    except KeyboardInterrupt:
        return design_args.interrupted(args)
    finally:
        runner.close()
    return design_args.report(result, args)
