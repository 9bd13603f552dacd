#include "hexapod/framed.hpp"

namespace hexapod {

namespace {

template <class Model>
Status framed_inverse_kinematics(const Model& model, const Frames& frames, const Pose& T_user_tool, LegVector& out) noexcept {
  if (!T_user_tool.is_finite()) return Status::InvalidInput;
  return model.inverse_kinematics(frames.platform_from_user_tool(T_user_tool), out);
}

void to_user_frame(const Frames& frames, FramedFkResult& out) noexcept {
  out.T_user_tool = frames.user_tool_from_platform(out.fk.T_base_platform);
}

template <class Tracker>
TrackStatus framed_update(Tracker& tracker, const Frames& frames, const LegVector& measurement, FramedTrackResult& out) noexcept {
  const TrackStatus status = tracker.update(measurement, out.track);
  out.T_user_tool = frames.user_tool_from_platform(out.track.T_base_platform);
  out.prediction_user_tool = frames.user_tool_from_platform(out.track.prediction);
  return status;
}

template <class Model>
MoveValidation framed_validate_move(const Model& model, const Frames& frames, const Pose& from, const Pose& to,
                                    const MoveOptions& options) noexcept {
  MoveOptions o = options;
  o.pivot = frames.pivot_in_platform();
  return validate_move(model, frames.platform_from_user_tool(from), frames.platform_from_user_tool(to), o);
}

template <class Model>
MoveValidation framed_validate_trajectory(const Model& model, const Frames& frames, const std::vector<Pose>& poses,
                                          const std::vector<double>& times, const TrajectoryLimits& limits) {
  std::vector<Pose> platform(poses.size());
  for (std::size_t k = 0; k < poses.size(); ++k) platform[k] = frames.platform_from_user_tool(poses[k]);
  TrajectoryLimits l = limits;
  l.move.pivot = frames.pivot_in_platform();
  return validate_trajectory(model, platform, times, l);
}

}  // namespace

Status inverse_kinematics(const StewartPlatform& model, const Frames& frames, const Pose& T_user_tool, LegVector& lengths) noexcept {
  return framed_inverse_kinematics(model, frames, T_user_tool, lengths);
}
Status inverse_kinematics(const GuidewayHexapod& model, const Frames& frames, const Pose& T_user_tool, LegVector& sliders) noexcept {
  return framed_inverse_kinematics(model, frames, T_user_tool, sliders);
}

Status solve(const ForwardKinematics& fk, const Frames& frames, const LegVector& lengths, const Pose& guess,
             FramedFkResult& out) noexcept {
  fk.solve(lengths, frames.platform_from_user_tool(guess), out.fk);
  to_user_frame(frames, out);
  return out.fk.status;
}
Status solve(const ForwardKinematics& fk, const Frames& frames, const LegVector& lengths, const Pose& guess,
             const FkOptions& options, FramedFkResult& out) noexcept {
  fk.solve(lengths, frames.platform_from_user_tool(guess), options, out.fk);
  to_user_frame(frames, out);
  return out.fk.status;
}
Status solve(const GuidewayForwardKinematics& fk, const Frames& frames, const LegVector& sliders, const Pose& guess,
             FramedFkResult& out) noexcept {
  fk.solve(sliders, frames.platform_from_user_tool(guess), out.fk);
  to_user_frame(frames, out);
  return out.fk.status;
}
Status solve(const GuidewayForwardKinematics& fk, const Frames& frames, const LegVector& sliders, const Pose& guess,
             const FkOptions& options, FramedFkResult& out) noexcept {
  fk.solve(sliders, frames.platform_from_user_tool(guess), options, out.fk);
  to_user_frame(frames, out);
  return out.fk.status;
}

TrackStatus update(StewartTracker& tracker, const Frames& frames, const LegVector& lengths, FramedTrackResult& out) noexcept {
  return framed_update(tracker, frames, lengths, out);
}
TrackStatus update(GuidewayTracker& tracker, const Frames& frames, const LegVector& sliders, FramedTrackResult& out) noexcept {
  return framed_update(tracker, frames, sliders, out);
}
bool reset(StewartTracker& tracker, const Frames& frames, const Pose& T_user_tool) noexcept {
  return tracker.reset(frames.platform_from_user_tool(T_user_tool));
}
bool reset(GuidewayTracker& tracker, const Frames& frames, const Pose& T_user_tool) noexcept {
  return tracker.reset(frames.platform_from_user_tool(T_user_tool));
}

MoveValidation validate_move(const StewartPlatform& model, const Frames& frames, const Pose& from, const Pose& to,
                             const MoveOptions& options) noexcept {
  return framed_validate_move(model, frames, from, to, options);
}
MoveValidation validate_move(const GuidewayHexapod& model, const Frames& frames, const Pose& from, const Pose& to,
                             const MoveOptions& options) noexcept {
  return framed_validate_move(model, frames, from, to, options);
}

MoveValidation validate_trajectory(const StewartPlatform& model, const Frames& frames, const std::vector<Pose>& poses,
                                   const std::vector<double>& times, const TrajectoryLimits& limits) {
  return framed_validate_trajectory(model, frames, poses, times, limits);
}
MoveValidation validate_trajectory(const GuidewayHexapod& model, const Frames& frames, const std::vector<Pose>& poses,
                                   const std::vector<double>& times, const TrajectoryLimits& limits) {
  return framed_validate_trajectory(model, frames, poses, times, limits);
}

}  // namespace hexapod
