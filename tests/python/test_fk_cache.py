"""hx.forward_kinematics keeps one solver per model (issue #15 item 5): the same answers as a fresh
ForwardKinematics, no reference that outlives the model, both hexapod types."""

import gc
import weakref

import numpy as np

import hexapod as hx


def test_cached_solver_gives_the_fresh_solvers_answers_for_both_types():
    for model, solver_type in [(hx.StewartPlatform.paper_type1(), hx.ForwardKinematics),
                               (hx.GuidewayHexapod.paper_type2(), hx.GuidewayForwardKinematics)]:
        home = model.home_pose()
        for twist in ([0.5, -0.3, 0.2, 0.01, -0.02, 0.03], [-0.2, 0.1, -0.4, -0.02, 0.01, 0.0]):
            T = hx.retract(home, np.array(twist))
            q = model.inverse_kinematics(T)
            fresh = solver_type(model).solve(q, home)
            for _ in range(2):  # first call builds the solver, the second reuses it
                r = hx.forward_kinematics(model, q, initial_guess=home)
                assert r.status == fresh.status == hx.Status.OK
                np.testing.assert_array_equal(r.pose, fresh.pose)
                assert r.sigma_min == fresh.sigma_min and r.iterations == fresh.iterations
        assert model in hx._fk_solvers


def test_cache_does_not_keep_the_model_alive():
    model = hx.StewartPlatform.paper_type1()
    T = model.home_pose()
    hx.forward_kinematics(model, model.inverse_kinematics(T), initial_guess=T)
    alive = weakref.ref(model)
    size = len(hx._fk_solvers)
    del model
    gc.collect()
    assert alive() is None
    assert len(hx._fk_solvers) == size - 1


def test_options_still_apply_with_a_cached_solver():
    model = hx.StewartPlatform.paper_type1()
    T = model.home_pose()
    q = model.inverse_kinematics(T)
    hx.forward_kinematics(model, q, initial_guess=T)
    r = hx.forward_kinematics(model, q, initial_guess=T, options=hx.FkOptions(compute_sigma_min=False))
    assert np.isnan(r.sigma_min)
