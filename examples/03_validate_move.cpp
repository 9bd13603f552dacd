// "Can I make this move?" checked along the whole path (certified between samples), the reason when
// not, and "how far can I go along each axis from here?". Both calls are noexcept, allocation-free
// and bounded (MoveOptions::max_evaluations).
#include <hexapod/hexapod.hpp>

#include <cmath>
#include <cstdio>

int main() {
  using namespace hexapod;
  const StewartPlatform platform = StewartPlatform::from_parameters([] {
    StewartParameters p;
    p.joint_half_angle = 50.0 * M_PI / 180.0;  // 50 deg joint cones (the struts lean 42 deg at home)
    p.strut_diameter = 2.0;
    return p;
  }());
  const Pose home = platform.home_pose();
  MoveOptions options;
  options.pivot = Vector3d(0.0, 0.0, 10.0);  // rotate about a point 10 above the tool tip

  const char* names[] = {"x", "y", "z", "rx", "ry", "rz"};
  const AxisLimits limits = axis_limits(platform, home, options);
  if (limits.status != Status::Ok) return 1;
  std::printf("axis limits from home (rotations in deg):\n");
  for (int k = 0; k < 6; ++k) {
    const double unit = k < 3 ? 1.0 : 180.0 / M_PI;
    std::printf("  %-2s [%9.4f, %9.4f]  stopped by %s | %s\n", names[k], unit * limits.limits(k, 0), unit * limits.limits(k, 1),
                to_string(limits.reason[k][0]), to_string(limits.reason[k][1]));
  }

  // Two moves: a short tilt that is fine, and a long slide that leaves the workspace somewhere.
  Pose tilt = home;
  tilt.rotation = so3_exp(Vector3d(0.1, 0.0, 0.0));
  tilt.translation += home.rotation * options.pivot - tilt.rotation * options.pivot;  // keep the pivot in place
  Pose slide = home;
  slide.translation.x() += 1.5 * limits.limits(0, 1);
  int failures = 0;
  for (const Pose& target : {tilt, slide}) {
    const MoveValidation r = validate_move(platform, home, target, options);
    if (r.status != Status::Ok) return 1;
    if (r.feasible) std::printf("move feasible (%d poses evaluated)\n", r.evaluations);
    else std::printf("move infeasible: %s of leg %d at s = %.9f (%d poses evaluated)\n", to_string(r.reason), r.leg, r.first_violation, r.evaluations);
    failures += !r.feasible;
  }
  // The slide stops where the x limit says (1 / 1.5 of the way).
  const MoveValidation r = validate_move(platform, home, slide, options);
  return failures == 1 && std::abs(r.first_violation - 1.0 / 1.5) < 1e-6 ? 0 : 1;
}
