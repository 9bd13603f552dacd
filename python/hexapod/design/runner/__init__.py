"""Where a design run's evaluations execute (Dask: a local cluster or an existing one)."""
from .dask import DEFAULT_WORKERS, DaskRunner, RunTimeout

__all__ = ["DaskRunner", "RunTimeout", "DEFAULT_WORKERS"]
