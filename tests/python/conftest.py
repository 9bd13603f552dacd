import os

import numpy as np
import pytest


def sample_count(default: int) -> int:
    """Random sample count: small in CI, HEXAPOD_TEST_SAMPLES for long runs."""
    return int(os.environ.get("HEXAPOD_TEST_SAMPLES", default))


@pytest.fixture
def rng():
    return np.random.default_rng(12345)
