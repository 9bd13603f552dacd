"""When the tracker flags an ambiguous branch (near_singular / branch_jump), ask for the nearby assembly
modes: every real FK solution for the measured lengths, sorted by distance from the tracker's answer.
Movement B on the division-point platform crosses the singular surface, where two branches merge."""

import numpy as np

from hexapod import _core as hx

platform = hx.division_point_hexapod()
truth = hx.sample_paper_trajectory("B")
tracker = hx.StewartTracker(platform, truth[0])
lengths = platform.inverse_kinematics(truth)
far_gap = hx.nearby_assembly_modes(platform, lengths[0], truth[0])[1].distance
for k, q in enumerate(lengths):
    r = tracker.update(q)
    if r.status not in (hx.TrackStatus.NEAR_SINGULAR, hx.TrackStatus.BRANCH_JUMP):
        continue
    # Set-up path call (allocates, ~10 ms): only when the monitor warns, not every cycle.
    modes = hx.nearby_assembly_modes(platform, q, r.pose)
    print(f"cycle {k}: tracker says {r.status.name}; {len(modes)} assembly modes for these lengths:")
    for m in modes[:4]:
        print(f"  distance {m.distance:10.3e}  t = {np.array2string(m.pose[:3, 3], precision=3)}  "
              f"sigma_min {m.mode.sigma_min:.2e}")
    assert modes[0].distance < 1e-6  # the tracker's branch comes first
    print(f"nearest other branch: {modes[1].distance:.3e} length units away (at the start: {far_gap:.3f})")
    break
else:
    raise SystemExit("the tracker never flagged an ambiguous branch")
