// The names of the FK enums (hexapod/fk/options.hpp).
#include "hexapod/fk/options.hpp"

namespace hexapod {

const char* to_string(Formulation formulation) noexcept {
  switch (formulation) {
    case Formulation::LengthSO3: return "length_so3";
    case Formulation::SquaredRpy: return "squared_rpy";
    case Formulation::Canonical: return "canonical";
    case Formulation::SquaredQuaternion: return "squared_quaternion";
  }
  return "unknown";
}

const char* to_string(Algorithm algorithm) noexcept {
  switch (algorithm) {
    case Algorithm::NewtonRaphson: return "newton_raphson";
    case Algorithm::NewtonConstantJacobian: return "newton_constant_jacobian";
    case Algorithm::HookeJeeves: return "hooke_jeeves";
    case Algorithm::SteepestDescent: return "steepest_descent";
    case Algorithm::FletcherPowell: return "fletcher_powell";
    case Algorithm::LevenbergMarquardt: return "levenberg_marquardt";
  }
  return "unknown";
}

}  // namespace hexapod
