#pragma once
// Status codes of the real-time path. Non-negative: an answer was produced; negative: none was.

namespace hexapod {

enum class Status : int {
  Ok = 0,
  MaxIterations = 1,     ///< iterative solver stopped at its bound without meeting the tolerance
  NearSingular = 2,      ///< answer produced, but the Jacobian is close to singular
  BranchJump = 3,        ///< tracker: the solution left the predicted branch
  InvalidInput = -1,     ///< NaN/Inf or out-of-domain input
  Unreachable = -2,      ///< pose or lengths outside the mechanism's limits / no real solution
  SingularJacobian = -3, ///< Jacobian singular at the point (e.g. strut perpendicular to its guideway)
  Unsupported = -4,      ///< the method cannot handle this geometry (e.g. F2 on a non-planar platform)
};

/// A short stable name ("ok", "invalid_input", ...). Real-time safe: no allocation, no exceptions.
const char* to_string(Status status) noexcept;

/// True when an answer was produced (status >= 0).
constexpr bool has_answer(Status status) noexcept { return static_cast<int>(status) >= 0; }

}  // namespace hexapod
