// One-off search for the preset `division_point_hexapod()` (kept for reproducibility; docs/tracking/README.md):
//   cmake --build build/dev --target find_division_geometry && build/dev/tools/find_division_geometry [samples] [seed]
// Random planar 6-6 geometries in the frames of the paper's eq. 18 (b1 = p1 = 0, b2 and p2 on the
// x axis), coordinates on a 0.5 grid. Kept: det J keeps its sign along movement A (no singularity)
// and changes sign along movement B (B crosses the singular surface: a division point where two
// real FK solutions merge). Ranked by A's smallest sigma_min (normalised) times the characteristic
// length (the pose error's rounding floor scales with its inverse), times B's crossing speed.
#include <cstdio>
#include <cstdlib>
#include <random>

#include <Eigen/LU>
#include <hexapod/hexapod.hpp>
#include <hexapod/tracking/trajectory.hpp>

using namespace hexapod;

struct Scan {
  int sign_changes = 0;
  double min_sigma = 1e300;   // normalised sigma_min over the run
  double min_abs_det = 1e300;
  double crossing_slope = 0;  // smallest |d det / dt| at a crossing (transversality)
  bool ok = true;
};

Scan scan(const StewartPlatform& s, PaperTrajectory which, bool with_svd) {
  Scan out;
  double previous = 0.0;
  Matrix6d J;
  for (int k = 0; k <= 4000; ++k) {
    const Pose T = paper_trajectory_pose(which, 1e-3 * k);
    LegVector q;
    s.inverse_kinematics(T, q);
    if (!(q.minCoeff() > 0.5)) out.ok = false;
    s.jacobian(T, J);
    J.rightCols<3>() /= s.characteristic_length();
    const double d = J.determinant();
    if (k > 0 && (d > 0) != (previous > 0)) {
      ++out.sign_changes;
      const double slope = std::abs(d - previous) / 1e-3;
      out.crossing_slope = out.sign_changes == 1 ? slope : std::min(out.crossing_slope, slope);
    }
    out.min_abs_det = std::min(out.min_abs_det, std::abs(d));
    if (with_svd) out.min_sigma = std::min(out.min_sigma, kinematic_metrics(J).sigma_min);
    previous = d;
  }
  return out;
}

int main(int argc, char** argv) {
  const int samples = argc > 1 ? std::atoi(argv[1]) : 20000;
  std::mt19937 rng(argc > 2 ? std::atoi(argv[2]) : 7);
  std::uniform_int_distribution<int> grid(-8, 8);  // x 0.5 -> [-4, 4]
  double best = -1;
  for (int n = 0; n < samples; ++n) {
    StewartGeometry g;
    g.base_anchors.setZero();
    g.platform_anchors.setZero();
    g.base_anchors(0, 1) = 0.5 * std::uniform_int_distribution<int>(2, 10)(rng);
    g.platform_anchors(0, 1) = 0.5 * std::uniform_int_distribution<int>(2, 8)(rng);
    for (int i = 2; i < 6; ++i) {
      g.base_anchors(0, i) = 0.5 * grid(rng) + 2.0;
      g.base_anchors(1, i) = 0.5 * grid(rng);
      g.platform_anchors(0, i) = 0.5 * grid(rng) + 1.5;
      g.platform_anchors(1, i) = 0.5 * grid(rng);
    }
    // At x = y = 0, R = I the platform should sit roughly over the base.
    const Vector3d offset = g.base_anchors.rowwise().mean() - g.platform_anchors.rowwise().mean();
    if (offset.head<2>().norm() > 1.5) continue;
    bool spread = true;
    for (int i = 0; i < 6; ++i)
      for (int j = i + 1; j < 6; ++j)
        spread = spread && (g.base_anchors.col(i) - g.base_anchors.col(j)).norm() >= 1.0 &&
                 (g.platform_anchors.col(i) - g.platform_anchors.col(j)).norm() >= 1.0;
    // No three joints of a platform on one line (that would be a special, not a general, 6-6).
    for (int i = 0; i < 6 && spread; ++i)
      for (int j = i + 1; j < 6 && spread; ++j)
        for (int k = j + 1; k < 6 && spread; ++k)
          for (const Anchors* a : {&g.base_anchors, &g.platform_anchors}) {
            const Vector3d u = a->col(j) - a->col(i), v = a->col(k) - a->col(i);
            spread = spread && std::abs(u.x() * v.y() - u.y() * v.x()) >= 0.5;
          }
    if (!spread) continue;
    g.min_length = 0.0;
    g.max_length = 100.0;
    try {
      const StewartPlatform s(g);
      const Scan a = scan(s, PaperTrajectory::A, false);
      if (!a.ok || a.sign_changes != 0) continue;
      const Scan b = scan(s, PaperTrajectory::B, false);
      if (!b.ok || b.sign_changes < 1 || b.sign_changes > 2) continue;
      const Scan a2 = scan(s, PaperTrajectory::A, true);
      const Scan b2 = scan(s, PaperTrajectory::B, true);
      // Rounding floor of the pose error ~ eps * q / (sigma_min * L): favour large sigma_min * L on A.
      const double score = a2.min_sigma * s.characteristic_length() * std::min(1.0, b.crossing_slope);
      if (score <= best) continue;
      best = score;
      std::printf("n=%d L=%.3f score=%.4g A: min sigma %.4g | B: %d crossings, slope %.3g, min sigma %.3g\n", n, s.characteristic_length(), score,
                  a2.min_sigma, b.sign_changes, b.crossing_slope, b2.min_sigma);
      for (int r = 0; r < 2; ++r) {
        std::printf("  base r%d:", r);
        for (int i = 0; i < 6; ++i) std::printf(" %5.2f", g.base_anchors(r, i));
        std::printf("\n");
      }
      for (int r = 0; r < 2; ++r) {
        std::printf("  plat r%d:", r);
        for (int i = 0; i < 6; ++i) std::printf(" %5.2f", g.platform_anchors(r, i));
        std::printf("\n");
      }
    } catch (const InvalidGeometry&) {
    }
  }
}
