// Fuzz target: forward kinematics, every formulation x algorithm, with fuzzed lengths, initial
// guesses and options. Contract: set-up throws only InvalidGeometry; solve() returns a defined
// status equal to out.status; iterations stay within max_iterations; an answer (Ok/NearSingular)
// is a finite rigid pose whose strut lengths reproduce the input to the accept tolerance, with a
// finite residual; non-finite lengths or guesses give InvalidInput. solve_batch (SIMD lanes for
// length_so3 + NR, docs/fk_lanes.md) gives every row what solve() gives, bit for bit.
#include <cmath>
#include <cstring>
#include <optional>

#include "contracts.hpp"
#include "hexapod/errors.hpp"
#include "hexapod/fk/forward_kinematics.hpp"
#include "make_geometry.hpp"
#include "make_options.hpp"

using namespace hexapod;
using hexapod::fuzz::FuzzInput;

namespace {

bool same_bits(const FkResult& a, const FkResult& b) {
  const auto same = [](double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; };
  bool out = a.status == b.status && a.iterations == b.iterations && a.evaluations == b.evaluations &&
             same(a.residual_norm, b.residual_norm) && same(a.sigma_min, b.sigma_min);
  for (int i = 0; i < 3; ++i) {
    out = out && same(a.T_base_platform.translation[i], b.T_base_platform.translation[i]);
    for (int j = 0; j < 3; ++j) out = out && same(a.T_base_platform.rotation(i, j), b.T_base_platform.rotation(i, j));
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzInput in(data, size);
  double scale = 1.0;
  const std::optional<StewartPlatform> hexa = hexapod::fuzz::make_platform(in, scale);
  if (!hexa) return 0;
  const FkOptions options = hexapod::fuzz::make_fk_options(in);
  const bool options_ok = check_fk_options(options) == Status::Ok;
  std::optional<ForwardKinematics> fk;
  try {
    fk.emplace(*hexa, options);
  } catch (const InvalidGeometry&) {
    HEXAPOD_FUZZ_CHECK(!options_ok);  // only bad options may be refused here
    fk.emplace(*hexa);               // then solve with per-call options below
  }
  const Pose home = hexa->home_pose();
  Pose target = in.pose(0.3 * scale, -0.3 * scale, 0.3 * scale);
  target.translation += home.translation;
  LegVector q;
  hexa->inverse_kinematics(target, q);
  const uint8_t mode = in.byte() % 4;
  if (mode == 1) {
    for (int i = 0; i < kNumLegs; ++i) q[i] *= 1.0 + in.number(-0.05, 0.05);  // maybe no real solution
  } else if (mode == 2) {
    for (int i = 0; i < kNumLegs; ++i) q[i] = scale * in.number(-1.0, 4.0);
  }
  Pose guess = home;
  if (in.byte() & 1) guess = in.pose(scale, -scale, 3.0 * scale);

  FkResult out;
  const Status status = fk->solve(q, guess, options, out);
  const double unit = std::max(1.0, q.maxCoeff());
  hexapod::fuzz::check_fk_result(options, options_ok, status, out, unit);
  if (!q.allFinite() || !guess.is_finite()) HEXAPOD_FUZZ_CHECK(status == Status::InvalidInput);
  if (status == Status::Ok || status == Status::NearSingular) {
    LegVector back;
    const Status ik = hexa->inverse_kinematics(out.T_base_platform, back);
    HEXAPOD_FUZZ_CHECK(ik != Status::InvalidInput);
    // The reported residual is the real one (recomputed here, up to rounding of the coordinates).
    const double size = std::max({unit, out.T_base_platform.translation.cwiseAbs().maxCoeff(),
                                  hexa->base_anchors().cwiseAbs().maxCoeff()});
    HEXAPOD_FUZZ_CHECK((back - q).cwiseAbs().maxCoeff() <= out.residual_norm + 1e-12 * size);
  }
  // solve_batch, with the fuzzed options turned into the pair the lanes run (other pairs take the
  // scalar loop): two rows, the second from home. Kept small: it runs on every input.
  FkOptions lane_options = options;
  lane_options.formulation = Formulation::LengthSO3;
  lane_options.algorithm = Algorithm::NewtonRaphson;
  const LegVector rows[2] = {q, LegVector(q * 1.01)};
  const Pose guesses[2] = {guess, home};
  FkResult batch[2], single;
  fk->solve_batch(rows, 2, guesses, BatchGuesses::PerRow, lane_options, batch);
  const bool same_pair = options.formulation == lane_options.formulation && options.algorithm == lane_options.algorithm;
  if (!same_pair) fk->solve(rows[0], guesses[0], lane_options, single);
  HEXAPOD_FUZZ_CHECK(same_bits(batch[0], same_pair ? out : single));
  fk->solve(rows[1], guesses[1], lane_options, single);
  HEXAPOD_FUZZ_CHECK(same_bits(batch[1], single));
  return 0;
}
