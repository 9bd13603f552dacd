"""WorkspaceOptions.prune_outside (the proven-outside skipping of the evaluation): the same arrays and
summary with and without it, from Python, on both paper presets as ``hexapod evaluate`` runs them."""
import numpy as np
import pytest

import hexapod as hx
from hexapod.evaluation import EvaluationSettings
from hexapod.geometry_io import preset


@pytest.mark.parametrize("name", ["paper-type1", "paper-type2"])
def test_pruning_gives_the_same_arrays(name):
    settings = EvaluationSettings(step=5.0, tilt_levels=2, azimuths=8)
    model = settings.model_for(preset(name).build())
    results = []
    for prune in (False, True):
        options = settings.options()
        assert options.prune_outside  # on by default
        options.prune_outside = prune
        results.append(hx._core.evaluate_workspace(model, options))
    full, pruned = results
    assert pruned.inside_count == full.inside_count > 20
    for field in ("limit", "condition_number", "sigma_min", "manipulability"):
        a, b = np.asarray(getattr(full, field)), np.asarray(getattr(pruned, field))
        assert a.tobytes() == b.tobytes(), field  # bit for bit, NaN outside included
    assert pruned.condition_number_summary.mean == full.condition_number_summary.mean
    assert pruned.spun_orientations == full.spun_orientations


def test_prune_outside_is_an_option_field():
    options = hx._core.WorkspaceOptions(prune_outside=False)
    assert options.prune_outside is False
    with pytest.raises(TypeError):
        options.prune_outside = "yes"
