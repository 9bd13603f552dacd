#pragma once
// Batch loops over poses for any hexapod model: the loop runs in C++ with the GIL released.

#include <limits>

#include "convert.hpp"
#include "interrupt.hpp"
#include "metrics_result.hpp"
#include "hexapod/constraints.hpp"
#include "hexapod/metrics.hpp"

namespace hexapod::bindings {

/// Calls `compute(pose, out_row)` for every pose of `poses` (see pose_batch) with the GIL released;
/// `compute` writes `row_size` doubles and returns false to mark the row as "no answer" (NaN-filled).
/// Returns the array of shape batch_shape(tail); `statuses`, when given, receives one int per pose.
template <class Compute>
py::array_t<double> map_poses(const py::handle& poses, std::vector<py::ssize_t> tail, Compute compute,
                              bool raise_on_no_answer, const char* what) {
  const PoseBatch batch = pose_batch(poses);
  py::ssize_t row_size = 1;
  for (const auto d : tail) row_size *= d;
  py::array_t<double> out(batch_shape(batch, tail));
  double* data = out.mutable_data();
  py::ssize_t bad_pose = -1, no_answer = -1;
  {
    py::gil_scoped_release release;
    // Pose k + 1 is read before pose k is computed: compute() loading a pose whose stores are still
    // in flight stalls store-to-load forwarding (~14 ns per pose measured, 2/3 of the IK itself).
    Pose slots[2];
    InterruptPoll interrupt(4096);  // Ctrl-C in a batch of millions: KeyboardInterrupt, `out` dropped
    bool next_ok = batch.count == 0 || batch.read(0, slots[0]);
    for (py::ssize_t k = 0; k < batch.count; ++k) {
      interrupt.poll();
      if (!next_ok) {
        bad_pose = k;
        break;
      }
      const Pose& pose = slots[k & 1];
      next_ok = k + 1 == batch.count || batch.read(k + 1, slots[(k + 1) & 1]);
      double* row = data + k * row_size;
      if (!compute(pose, row)) {
        for (py::ssize_t j = 0; j < row_size; ++j) row[j] = std::numeric_limits<double>::quiet_NaN();
        if (no_answer < 0) no_answer = k;
      }
    }
  }
  if (bad_pose >= 0) throw_bad_pose("poses", bad_pose, batch.single);
  if (no_answer >= 0 && (batch.single || raise_on_no_answer))
    throw InvalidArgument(std::string(what) + (batch.single ? "" : " for poses[" + std::to_string(no_answer) + "]") +
                          ": no answer at this pose (singular or unreachable); rows without an answer are NaN in batches");
  return out;
}

/// Jacobian of any model with `Status jacobian(const Pose&, Matrix6d&) const noexcept`.
template <class Model>
py::array_t<double> batch_jacobian(const Model& model, const py::handle& poses) {
  return map_poses(
      poses, {6, 6},
      [&](const Pose& pose, double* row) {
        Matrix6d J;
        if (model.jacobian(pose, J) != Status::Ok) return false;
        Eigen::Map<Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>{row} = J;
        return true;
      },
      false, "jacobian");
}

/// Inverse kinematics of any model with `Status inverse_kinematics(const Pose&, LegVector&) const`.
template <class Model>
py::array_t<double> batch_inverse_kinematics(const Model& model, const py::handle& poses) {
  return map_poses(
      poses, {kNumLegs},
      [&](const Pose& pose, double* row) {
        // Out-of-stroke values are returned (reachable() tells); InvalidInput writes nothing.
        LegVector q;
        if (model.inverse_kinematics(pose, q) == Status::InvalidInput) return false;
        Eigen::Map<LegVector>{row} = q;
        return true;
      },
      false, "inverse_kinematics");
}

/// Metrics at poses: a KinematicMetrics of floats for one pose, of arrays with N rows for a batch.
template <class Model>
MetricsResult batch_metrics(const Model& model, const py::handle& poses, py::object characteristic_length) {
  double length = model.characteristic_length();
  if (!characteristic_length.is_none()) {
    try {
      length = characteristic_length.cast<double>();
    } catch (const py::cast_error&) {
      throw InvalidArgument("characteristic_length: expected a number, got " +
                            std::string(py::str(py::type::handle_of(characteristic_length).attr("__name__"))));
    }
  }
  if (!(length > 0.0) || !std::isfinite(length))
    throw InvalidArgument("characteristic_length must be finite and > 0 (got " + std::to_string(length) + ")");
  const py::array_t<double> values = map_poses(
      poses, {10},
      [&](const Pose& pose, double* row) {
        Matrix6d J;
        if (model.jacobian(pose, J) != Status::Ok) return false;
        const KinematicMetrics m = kinematic_metrics(J, length);
        Eigen::Map<Vector6d>{row} = m.singular_values;
        row[6] = m.condition_number, row[7] = m.sigma_min, row[8] = m.sigma_max, row[9] = m.manipulability;
        return true;
      },
      false, "metrics");
  const PoseBatch shape_probe = pose_batch(poses);
  if (shape_probe.single) {
    KinematicMetrics m;
    const double* v = values.data();
    m.singular_values = Eigen::Map<const Vector6d>(v);
    m.condition_number = v[6], m.sigma_min = v[7], m.sigma_max = v[8], m.manipulability = v[9];
    return metrics_result(m);
  }
  const auto all = values.unchecked<2>();
  const py::ssize_t n = shape_probe.count;
  py::array_t<double> sv({n, py::ssize_t(6)}), kappa(n), smin(n), smax(n), manip(n);
  for (py::ssize_t k = 0; k < n; ++k) {
    for (int j = 0; j < 6; ++j) sv.mutable_at(k, j) = all(k, j);
    kappa.mutable_at(k) = all(k, 6), smin.mutable_at(k) = all(k, 7), smax.mutable_at(k) = all(k, 8),
    manip.mutable_at(k) = all(k, 9);
  }
  return metrics_result(sv, kappa, smin, smax, manip);
}

/// check_constraints at poses: a Constraint for one pose, an int array of Constraint codes for a batch.
template <class Model>
py::object batch_constraints(const Model& model, const py::handle& poses) {
  const py::array_t<double> codes = map_poses(
      poses, {1},
      [&](const Pose& pose, double* row) {
        row[0] = static_cast<double>(model.check_constraints(pose));
        return true;
      },
      false, "check_constraints");
  const PoseBatch probe = pose_batch(poses);
  if (probe.single) return py::cast(static_cast<Constraint>(static_cast<int>(codes.data()[0])));
  py::array_t<int> out(probe.count);
  for (py::ssize_t k = 0; k < probe.count; ++k) out.mutable_at(k) = static_cast<int>(codes.at(k, 0));
  return std::move(out);
}

}  // namespace hexapod::bindings
