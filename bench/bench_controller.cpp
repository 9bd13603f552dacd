// Controller features: certified validate_move against the naive check (check_constraints at 1000
// equally spaced poses, which can miss narrow windows), axis_limits, and the frame / leg-map calls
// against one IK. Usage: bench_controller [moves=200] [repeats=15] (see bench/README.md).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include <hexapod/hexapod.hpp>

#include "bench_timing.hpp"

using namespace hexapod;
using hexapod::bench::keep;
using hexapod::bench::print_row;
using hexapod::bench::time_per_item;

namespace {

template <class Model>
void run(const char* name, const Model& model, int moves, int repeats) {
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Pose home = model.home_pose();
  const double size = model.characteristic_length();
  std::vector<Pose> from, to;
  for (int k = 0; k < moves; ++k) {
    Vector6d a, b;
    for (int i = 0; i < 6; ++i) a[i] = (i < 3 ? 0.05 * size : 0.05) * unit(rng), b[i] = (i < 3 ? 0.3 * size : 0.3) * unit(rng);
    from.push_back(retract(home, a));
    to.push_back(retract(home, b));
  }
  std::printf("-- %s: %d random moves (start within 5 %%, end within 30 %% of the size / 0.3 rad of home) --\n", name, moves);
  int infeasible = 0;
  long evaluations = 0;
  for (int k = 0; k < moves; ++k) {
    const MoveValidation r = validate_move(model, from[k], to[k]);
    infeasible += !r.feasible;
    evaluations += r.evaluations;
  }
  std::printf("   %d infeasible, %.1f pose evaluations per move on average\n", infeasible, double(evaluations) / moves);
  const auto sampled = time_per_item([&] {
    for (int k = 0; k < moves; ++k) {
      const StraightMove move = StraightMove::between(from[k], to[k], Vector3d::Zero());
      int first = -1;
      for (int i = 0; i <= 1000 && first < 0; ++i)
        if (model.check_constraints(move.at(i / 1000.0)) != Constraint::None) first = i;
      keep(first);
    }
  }, moves, repeats);
  print_row("baseline: check_constraints at 1001 poses", sampled);
  const auto certified = time_per_item([&] {
    for (int k = 0; k < moves; ++k) keep(validate_move(model, from[k], to[k]));
  }, moves, repeats);
  print_row("validate_move (certified)", certified, sampled.median);
  MoveOptions sigma;
  sigma.min_sigma = 0.05;
  const auto with_sigma = time_per_item([&] {
    for (int k = 0; k < moves; ++k) keep(validate_move(model, from[k], to[k], sigma));
  }, moves, repeats);
  print_row("validate_move with min_sigma = 0.05", with_sigma, sampled.median);
  // sigma_min near a tangency: per move, min_sigma 1e-6 (relative) below the smallest sigma_min of
  // 1001 samples, i.e. the move clears the margin by about that much (the certificate's hard case);
  // the baseline samples sigma_min (an SVD) at the same 1001 poses.
  const double Lc = model.characteristic_length();
  auto sigma_at = [&](const Pose& T) {
    Matrix6d J;
    return model.jacobian(T, J) == Status::Ok ? kinematic_metrics(J, Lc).sigma_min : 0.0;
  };
  // Only the moves feasible without min_sigma: on the others the search stops at the first violation.
  std::vector<int> clear;
  for (int k = 0; k < moves; ++k)
    if (validate_move(model, from[k], to[k]).feasible) clear.push_back(k);
  const int n_clear = std::max<int>(1, static_cast<int>(clear.size()));
  std::vector<MoveOptions> tangent(moves);
  for (const int k : clear) {
    const StraightMove move = StraightMove::between(from[k], to[k], Vector3d::Zero());
    double least = 1e300;
    for (int i = 0; i <= 1000; ++i) least = std::min(least, sigma_at(move.at(i / 1000.0)));
    tangent[k].min_sigma = least * (1.0 - 1e-6);
  }
  long tangent_evaluations = 0;
  int tangent_undecided = 0;
  int tangent_infeasible = 0;
  for (const int k : clear) {
    const MoveValidation r = validate_move(model, from[k], to[k], tangent[k]);
    tangent_evaluations += r.evaluations;
    tangent_undecided += r.status == Status::MaxIterations;
    tangent_infeasible += !r.feasible;
  }
  const auto sampled_sigma = time_per_item([&] {
    for (const int k : clear) {
      const StraightMove move = StraightMove::between(from[k], to[k], Vector3d::Zero());
      double least = 1e300;
      for (int i = 0; i <= 1000; ++i) {
        const Pose T = move.at(i / 1000.0);
        keep(model.check_constraints(T));
        least = std::min(least, sigma_at(T));
      }
      keep(least);
    }
  }, n_clear, repeats);
  print_row("baseline: check_constraints + sigma_min at 1001 poses", sampled_sigma);
  const auto certified_tangent = time_per_item([&] {
    for (const int k : clear) keep(validate_move(model, from[k], to[k], tangent[k]));
  }, n_clear, repeats);
  print_row("validate_move, min_sigma 1e-6 below the move's least sigma_min", certified_tangent, sampled_sigma.median);
  std::printf("   on the %d moves feasible without min_sigma: %.1f pose evaluations per move on average, %d infeasible "
              "(a dip between the 1001 samples), %d undecided (evaluation cap)\n",
              static_cast<int>(clear.size()), double(tangent_evaluations) / n_clear, tangent_infeasible, tangent_undecided);
  const int poses = std::max(1, moves / 10);
  const auto limits = time_per_item([&] {
    for (int k = 0; k < poses; ++k) keep(axis_limits(model, from[k]));
  }, poses, repeats);
  print_row("axis_limits (12 ends)", limits, sampled.median);
  LegVector q;
  const auto ik = time_per_item([&] {
    for (int k = 0; k < moves; ++k) {
      model.inverse_kinematics(from[k], q);
      keep(q);
    }
  }, moves, repeats);
  print_row("baseline 2: inverse_kinematics", ik);
  Frames frames;
  frames.T_base_user.translation = Vector3d(1.0, 2.0, 3.0);
  frames.T_platform_tool.translation = Vector3d(0.0, 0.0, 5.0);
  Vector6d twist;
  twist << 0.1, 0.2, 0.3, 0.01, 0.02, 0.03;
  const auto frames_ik = time_per_item([&] {
    for (int k = 0; k < moves; ++k) {
      model.inverse_kinematics(frames.platform_from_user_tool(from[k]), q);
      keep(q);
    }
  }, moves, repeats);
  print_row("platform_from_user_tool + IK", frames_ik, ik.median);
  const auto framed_ik = time_per_item([&] {
    for (int k = 0; k < moves; ++k) {
      inverse_kinematics(model, frames, from[k], q);  // framed.hpp: the tool pose in the user frame
      keep(q);
    }
  }, moves, repeats);
  print_row("inverse_kinematics(model, frames, T_user_tool)", framed_ik, ik.median);
  const auto rates = time_per_item([&] {
    for (int k = 0; k < moves; ++k) {
      leg_rates_from_twist(model, from[k], twist, q);
      keep(q);
    }
  }, moves, repeats);
  print_row("leg_rates_from_twist (J x)", rates, ik.median);
  const auto forces = time_per_item([&] {
    for (int k = 0; k < moves; ++k) {
      leg_forces_from_wrench(model, from[k], twist, q);
      keep(q);
    }
  }, moves, repeats);
  print_row("leg_forces_from_wrench (J^-T w, LU)", forces, ik.median);
}

}  // namespace

int main(int argc, char** argv) {
  const int moves = argc > 1 ? std::max(10, std::atoi(argv[1])) : 200;
  const int repeats = argc > 2 ? std::max(3, std::atoi(argv[2])) : 15;
  StewartParameters p;
  p.joint_half_angle = 50.0 * M_PI / 180.0;
  p.strut_diameter = 2.0;
  run("paper type 1 with 50 deg cones and struts of diameter 2", StewartPlatform::from_parameters(p), moves, repeats);
  GuidewayParameters g;
  g.joint_half_angle = 60.0 * M_PI / 180.0;
  g.strut_diameter = 1.0;
  run("paper type 2 with 60 deg cones and struts of diameter 1", GuidewayHexapod::from_parameters(g), moves, repeats);
  return 0;
}
