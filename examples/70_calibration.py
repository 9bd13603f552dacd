"""Kinematic calibration of a simulated machine (the Python twin of 70_calibration.cpp): choose where
to measure, "measure" a type-1 platform whose joints and sensor zeros are off, identify it, and
compare the nominal and the calibrated model on poses not measured (docs/calibration.md)."""

import numpy as np

import hexapod as hx

nominal = hx.StewartPlatform.paper_type1()
rng = np.random.default_rng(1)
real = hx.StewartPlatform(nominal.base_anchors + rng.normal(0, 0.2, (6, 3)),
                          nominal.platform_anchors + rng.normal(0, 0.2, (6, 3)),
                          min_length=nominal.min_length, max_length=nominal.max_length)
real = real.with_length_offsets(rng.normal(0, 0.5, 6))

candidates = hx.calibration_candidates(nominal, count=300)
design = hx.select_calibration_poses(nominal, candidates, k=30)
poses = candidates[design.indices]
readings = real.inverse_kinematics(poses) + rng.normal(0, 0.002, (30, 6))  # sensor noise 0.002

result = hx.calibrate(nominal, poses, readings)
print(result.table())
fresh = hx.calibration_candidates(nominal, count=100, seed=7)
for label, model in [("nominal", nominal), ("calibrated", result.model)]:
    error = model.inverse_kinematics(fresh) - real.inverse_kinematics(fresh)
    print(f"{label:>10} model: RMS reading error on 100 fresh poses {np.sqrt(np.mean(error ** 2)):.4f}")
print("identified offsets:", np.array2string(result.model.length_offsets, precision=3))
print("true offsets:      ", np.array2string(real.length_offsets, precision=3))
