// Kinematic calibration of a simulated machine (the C++ twin of 70_calibration.py): choose where to
// measure, "measure" a type-1 platform whose joints and sensor zeros are off, identify it, and
// compare the nominal and the calibrated model on poses not measured (docs/calibration.md).
#include <cmath>
#include <cstdio>
#include <hexapod/hexapod.hpp>
#include <random>
#include <vector>

int main() {
  using namespace hexapod;
  const StewartPlatform nominal = StewartPlatform::paper_type1();
  std::mt19937_64 rng(1);
  std::normal_distribution<double> joint(0.0, 0.2), zero(0.0, 0.5), noise(0.0, 0.002);
  StewartGeometry g = nominal.geometry();
  for (int i = 0; i < kNumLegs; ++i) {
    for (int k = 0; k < 3; ++k) g.base_anchors(k, i) += joint(rng), g.platform_anchors(k, i) += joint(rng);
    g.length_offsets[i] = zero(rng);
  }
  const StewartPlatform real(g);

  CandidateOptions where;
  where.count = 300;
  const std::vector<Pose> candidates = calibration_candidates(nominal, where);
  const CalibrationDesign design = select_calibration_poses(nominal, candidates, 30);
  std::vector<Pose> poses;
  std::vector<LegVector> readings;
  for (int k : design.indices) {
    LegVector q;
    real.inverse_kinematics(candidates[k], q);
    for (int i = 0; i < kNumLegs; ++i) q[i] += noise(rng);
    poses.push_back(candidates[k]);
    readings.push_back(q);
  }
  const CalibrationResult<StewartPlatform> result = calibrate(nominal, poses, readings);
  std::printf("status %s: RMS residual %.5f -> %.5f, %d iterations\n", to_string(result.status), result.rms_before,
              result.rms_after, result.iterations);

  where.count = 100;
  where.seed = 7;
  for (const auto& [label, model] : {std::pair<const char*, const StewartPlatform*>{"nominal", &nominal},
                                     std::pair<const char*, const StewartPlatform*>{"calibrated", &result.model}}) {
    double sum = 0.0;
    int n = 0;
    for (const Pose& T : calibration_candidates(nominal, where)) {
      LegVector a, b;
      model->inverse_kinematics(T, a);
      real.inverse_kinematics(T, b);
      sum += (a - b).squaredNorm(), n += kNumLegs;
    }
    std::printf("%10s model: RMS reading error on 100 fresh poses %.4f\n", label, std::sqrt(sum / n));
  }
  return result.status == CalibrationStatus::Ok ? 0 : 1;
}
