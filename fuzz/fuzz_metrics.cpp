// Fuzz target: kinematic_metrics on arbitrary 6x6 matrices and characteristic lengths.
#include "contracts.hpp"
#include "hexapod/metrics.hpp"

using namespace hexapod;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  hexapod::fuzz::FuzzInput in(data, size);
  const double magnitude = in.log_number(1e-6, 1e6);
  Matrix6d J;
  for (int i = 0; i < 36; ++i) J(i / 6, i % 6) = magnitude * in.number(-1.0, 1.0);
  if (in.byte() % 4 == 0) J.row(in.byte() % 6) = J.row(in.byte() % 6);  // rank-deficient
  const double length = in.log_number(1e-6, 1e6);
  const KinematicMetrics m = kinematic_metrics(J, length);
  hexapod::fuzz::check_metrics(J, length, m);
  return 0;
}
