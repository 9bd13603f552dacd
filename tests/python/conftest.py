import os

import numpy as np
import pytest


def sample_count(default: int) -> int:
    """Random sample count: small in CI, HEXAPOD_TEST_SAMPLES for long runs."""
    return int(os.environ.get("HEXAPOD_TEST_SAMPLES", default))


def work_size(full, sanitized):
    """`full`, or the smaller `sanitized` when scripts/sanitize.sh runs the tests against the
    ASan-built module (HEXAPOD_SANITIZED=1, several times slower): the same code paths and the
    same assertions on less work. Only for the few slowest tests."""
    return sanitized if os.environ.get("HEXAPOD_SANITIZED") == "1" else full


@pytest.fixture
def rng():
    return np.random.default_rng(12345)


# Hypothesis: deterministic in CI (derandomize: the same examples every run, no database), larger
# when asked: HEXAPOD_HYPOTHESIS_PROFILE=long with HEXAPOD_TEST_SAMPLES examples per property.
try:
    from hypothesis import HealthCheck, settings

    settings.register_profile(
        "ci", max_examples=30, derandomize=True, deadline=None, database=None,
        suppress_health_check=[HealthCheck.too_slow])
    settings.register_profile(
        "long", max_examples=sample_count(2000), derandomize=False, deadline=None,
        suppress_health_check=[HealthCheck.too_slow])
    settings.load_profile(os.environ.get("HEXAPOD_HYPOTHESIS_PROFILE", "ci"))
except ImportError:  # hypothesis is in requirements-dev.txt; tests that need it importorskip it
    pass
