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
#include "hexapod/status.hpp"
#include "hexapod/stewart.hpp"
#include "hexapod/types.hpp"
#include "hexapod/workspace.hpp"
