#include "hexapod/status.hpp"

namespace hexapod {

const char* to_string(Status status) noexcept {
  switch (status) {
    case Status::Ok: return "ok";
    case Status::MaxIterations: return "max_iterations";
    case Status::NearSingular: return "near_singular";
    case Status::BranchJump: return "branch_jump";
    case Status::InvalidInput: return "invalid_input";
    case Status::Unreachable: return "unreachable";
    case Status::SingularJacobian: return "singular_jacobian";
    case Status::Unsupported: return "unsupported";
  }
  return "unknown";
}

}  // namespace hexapod
