#pragma once
// The `frames=` keyword of IK, FK, the trackers and validate_move (hexapod/framed.hpp): with a
// Frames, every pose argument and every pose of the answer is the tool's pose in the user frame.

#include <optional>

#include "convert.hpp"
#include "hexapod/frames.hpp"

/// Frames or None, checked by the binding (a wrong type raises TypeError naming the argument).
HEXAPOD_TYPED_OBJECT(OptionalFrames, "hexapod._core.Frames | None")

namespace hexapod::bindings {

inline std::optional<Frames> frames_argument(const OptionalFrames& frames) {
  if (frames.is_none()) return std::nullopt;
  return cast_argument<Frames>(frames, "frames", "Frames or None");
}

/// The docstring sentence shared by every method with `frames=`.
inline constexpr const char* kFramesDoc =
    "\nWith frames (a Frames), pose arguments and answers are the tool's pose in the user frame\n"
    "(T_user_tool; frames.platform_from_user_tool converts), see docs/controller.md.";

}  // namespace hexapod::bindings
