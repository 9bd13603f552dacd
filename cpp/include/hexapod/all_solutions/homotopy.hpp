#pragma once
// The homotopy machinery of all assembly modes (solve_all.hpp), in one include:
//   study_system.hpp  the Study-parameter system F(x; P) and its Jacobian
//   start_system.hpp  the stored generic start system with its 40 solutions
//   path_tracker.hpp  the predictor-corrector path tracker (track_path, track_paths)

#include "hexapod/all_solutions/path_tracker.hpp"
#include "hexapod/all_solutions/start_system.hpp"
#include "hexapod/all_solutions/study_system.hpp"
