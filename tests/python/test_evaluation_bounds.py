"""The evaluation's automatic box comes from C++ (default_bounds(model, step=)), with its slack, so a
Python cross-section slices exactly the grid a 3-D run uses."""
import numpy as np
import pytest

import hexapod as hx
from hexapod.evaluation import EvaluationSettings, cross_section, evaluate


@pytest.mark.parametrize("name, step", [("paper-type1", 7.0), ("paper-type2", 6.5)])
def test_snapped_bounds_are_the_grid_of_a_3d_run(name, step):
    model = hx.preset(name)
    lower, upper = hx.default_bounds(model, step=step)
    raw_lower, raw_upper = hx.default_bounds(model)
    assert (lower <= raw_lower + 1e-9 * step).all() and (upper >= raw_upper - 1e-9 * step).all()
    np.testing.assert_allclose(np.round(lower / step), lower / step, atol=1e-12)  # multiples of the step
    result = evaluate(model, EvaluationSettings(step=step, tilt_levels=0, azimuths=1, spin_search=False)).result
    np.testing.assert_array_equal(result.origin, lower)
    np.testing.assert_allclose(result.origin + step * (np.array(result.shape) - 1), upper, rtol=0, atol=1e-9)
    section = cross_section(model, EvaluationSettings(step=step, tilt_levels=0, azimuths=1, spin_search=False),
                            "z", float(lower[2] + step * (result.shape[2] // 2)))
    np.testing.assert_array_equal(section.limit, np.asarray(result.limit)[:, :, result.shape[2] // 2])


def test_bad_step_is_refused():
    with pytest.raises(hx.HexapodError, match=r"step must be finite and > 0 \(got -1\)"):
        hx.default_bounds(hx.preset("paper-type1"), step=-1.0)
