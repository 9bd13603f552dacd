#pragma once
// Umbrella header: everything a controller needs.

#include "hexapod/all_solutions/solve_all.hpp"
#include "hexapod/constraints.hpp"
#include "hexapod/errors.hpp"
#include "hexapod/fk/forward_kinematics.hpp"
#include "hexapod/fk/guideway_fk.hpp"
#include "hexapod/fk/options.hpp"
#include "hexapod/guideway.hpp"
#include "hexapod/metrics.hpp"
#include "hexapod/pose.hpp"
#include "hexapod/presets.hpp"
#include "hexapod/status.hpp"
#include "hexapod/stewart.hpp"
#include "hexapod/types.hpp"
#include "hexapod/workspace.hpp"
#include "hexapod/tracking/predictor.hpp"
#include "hexapod/tracking/presets.hpp"
#include "hexapod/tracking/tracker.hpp"
#include "hexapod/tracking/trajectory.hpp"
#include "hexapod/tracking/simulation.hpp"
// calibration (set-up path)
#include "hexapod/calibration/calibrate.hpp"
#include "hexapod/calibration/pose_selection.hpp"

// Controller features (issue 16): frames and pivot, certified move validation, axis limits, velocities/statics.
#include "hexapod/axis_limits.hpp"
#include "hexapod/frames.hpp"
#include "hexapod/move_validation.hpp"
#include "hexapod/trajectory_validation.hpp"
#include "hexapod/velocity_statics.hpp"
#include "hexapod/framed.hpp"  // IK/FK/trackers/validate_move in the user's frames

#include "hexapod/version.hpp"  // generated: HEXAPOD_VERSION, HEXAPOD_VERSION_MAJOR/MINOR/PATCH
