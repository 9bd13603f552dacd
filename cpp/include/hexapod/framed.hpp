#pragma once
// IK, FK, trackers and move validation in the user's frames (frames.hpp): the caller gives and gets
// T_user_tool, the pose of the tool frame in the user frame, and the library does the algebra
//   T_base_platform = T_base_user * T_user_tool * T_platform_tool^-1      (Frames::platform_from_user_tool)
//   T_user_tool     = T_base_user^-1 * T_base_platform * T_platform_tool  (Frames::user_tool_from_platform).
// `frames` is read on every call, so a new tool, work frame or pivot takes effect on the next call;
// the trackers keep their state in the model's frame, so changing the frames never disturbs tracking.
// Every function here is noexcept and allocation-free (Real-time safe: no allocation, no exceptions),
// except validate_trajectory (set-up path, as the unframed one).

#include "hexapod/fk/forward_kinematics.hpp"
#include "hexapod/fk/guideway_fk.hpp"
#include "hexapod/frames.hpp"
#include "hexapod/guideway.hpp"
#include "hexapod/move_validation.hpp"
#include "hexapod/stewart.hpp"
#include "hexapod/tracking/tracker.hpp"
#include "hexapod/trajectory_validation.hpp"

#include <vector>

namespace hexapod {

/// A forward-kinematics answer in the user's frames.
struct FramedFkResult {
  Pose T_user_tool{};  ///< the answer: the tool pose in the user frame (of fk.T_base_platform)
  FkResult fk{};       ///< the solver's own result: T_base_platform, status, iterations, residual, sigma_min
};

/// A tracking cycle's answer in the user's frames.
struct FramedTrackResult {
  Pose T_user_tool{};             ///< the answer (the held pose when track.status < 0), tool in the user frame
  Pose prediction_user_tool{};    ///< the monitor's prediction, tool in the user frame
  TrackResult track{};            ///< the tracker's own result (platform poses in the base frame)
};

/// Leg lengths (sensor readings) for a tool pose given in the user frame. Real-time safe.
Status inverse_kinematics(const StewartPlatform& model, const Frames& frames, const Pose& T_user_tool,
                          LegVector& lengths) noexcept;
/// Slider parameters for a tool pose given in the user frame. Real-time safe.
Status inverse_kinematics(const GuidewayHexapod& model, const Frames& frames, const Pose& T_user_tool,
                          LegVector& sliders) noexcept;

/// FK from an initial guess of the tool pose in the user frame; the answer likewise (and the solver's
/// result in out.fk). Returns out.fk.status. Real-time safe.
Status solve(const ForwardKinematics& fk, const Frames& frames, const LegVector& lengths,
             const Pose& initial_guess_user_tool, FramedFkResult& out) noexcept;
Status solve(const ForwardKinematics& fk, const Frames& frames, const LegVector& lengths,
             const Pose& initial_guess_user_tool, const FkOptions& options, FramedFkResult& out) noexcept;
Status solve(const GuidewayForwardKinematics& fk, const Frames& frames, const LegVector& sliders,
             const Pose& initial_guess_user_tool, FramedFkResult& out) noexcept;
Status solve(const GuidewayForwardKinematics& fk, const Frames& frames, const LegVector& sliders,
             const Pose& initial_guess_user_tool, const FkOptions& options, FramedFkResult& out) noexcept;

/// One tracking cycle; the answer and the prediction as tool poses in the user frame. Returns
/// out.track.status. Real-time safe.
TrackStatus update(StewartTracker& tracker, const Frames& frames, const LegVector& lengths, FramedTrackResult& out) noexcept;
TrackStatus update(GuidewayTracker& tracker, const Frames& frames, const LegVector& sliders, FramedTrackResult& out) noexcept;
/// Restarts the tracker from a known tool pose in the user frame (as the trackers' reset()). Real-time safe.
bool reset(StewartTracker& tracker, const Frames& frames, const Pose& T_user_tool) noexcept;
bool reset(GuidewayTracker& tracker, const Frames& frames, const Pose& T_user_tool) noexcept;

/// Certified validation of the straight move between two tool poses given in the user frame, about
/// the frames' pivot (options.pivot is replaced by frames.pivot_in_platform()). The move is the same
/// motion whatever frame its ends are written in: the pivot's path is a segment in every frame, and
/// the geodesic of the tool's orientation is the geodesic of the platform's (R_tool = R_platform R_pt,
/// so log(R_tool,0^T R_tool,1) = R_pt^T log(R_platform,0^T R_platform,1) R_pt). Real-time safe.
MoveValidation validate_move(const StewartPlatform& model, const Frames& frames, const Pose& T_user_tool_from,
                             const Pose& T_user_tool_to, const MoveOptions& options = {}) noexcept;
MoveValidation validate_move(const GuidewayHexapod& model, const Frames& frames, const Pose& T_user_tool_from,
                             const Pose& T_user_tool_to, const MoveOptions& options = {}) noexcept;

/// validate_trajectory of tool poses given in the user frame, about the frames' pivot
/// (limits.move.pivot is replaced by frames.pivot_in_platform()). Set-up path, as validate_trajectory
/// (it takes vectors): allocates.
MoveValidation validate_trajectory(const StewartPlatform& model, const Frames& frames, const std::vector<Pose>& poses_user_tool,
                                   const std::vector<double>& times, const TrajectoryLimits& limits = {});
MoveValidation validate_trajectory(const GuidewayHexapod& model, const Frames& frames, const std::vector<Pose>& poses_user_tool,
                                   const std::vector<double>& times, const TrajectoryLimits& limits = {});

}  // namespace hexapod
