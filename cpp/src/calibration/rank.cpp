#include "calibration/rank.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace hexapod::detail {
namespace {

/// Gauss-Jordan on the rows of N^T: each basis vector then involves one pivot parameter and the
/// parameters it cannot be told apart from, which reads far better than raw singular vectors.
Eigen::MatrixXd reduced_basis(const Eigen::MatrixXd& null_space) {
  Eigen::MatrixXd M = null_space.transpose();
  const int k = static_cast<int>(M.rows()), n = static_cast<int>(M.cols());
  int row = 0;
  for (int col = 0; col < n && row < k; ++col) {
    int pivot = row;
    for (int i = row + 1; i < k; ++i)
      if (std::abs(M(i, col)) > std::abs(M(pivot, col))) pivot = i;
    if (std::abs(M(pivot, col)) < 1e-8) continue;
    M.row(pivot).swap(M.row(row));
    M.row(row) /= M(row, col);
    for (int i = 0; i < k; ++i)
      if (i != row) M.row(i) -= M(i, col) * M.row(row);
    ++row;
  }
  Eigen::MatrixXd basis = M.transpose();
  for (int j = 0; j < basis.cols(); ++j) {
    const double norm = basis.col(j).norm();
    if (norm > 0.0) basis.col(j) /= norm;
  }
  return basis;
}

}  // namespace

std::string combination_text(const Eigen::VectorXd& v, const std::vector<std::string>& names) {
  std::vector<int> order(static_cast<std::size_t>(v.size()));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return std::abs(v[a]) > std::abs(v[b]); });
  const double largest = std::abs(v[order[0]]);
  std::string text;
  int terms = 0;
  for (int j : order) {
    if (std::abs(v[j]) < 0.05 * largest) break;
    if (++terms > 6) {
      text += " ...";
      break;
    }
    char coefficient[32];
    std::snprintf(coefficient, sizeof coefficient, "%+.3f ", v[j]);
    text += (text.empty() ? "" : " ") + std::string(coefficient) + names[static_cast<std::size_t>(j)];
  }
  return text;
}

Eigen::VectorXd singular_values_of(const Eigen::MatrixXd& J) { return Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues(); }

RankReport rank_report(const Eigen::MatrixXd& J, double tolerance, const std::vector<std::string>& names) {
  RankReport report;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullV);
  report.singular_values = svd.singularValues();
  report.V = svd.matrixV();
  const int n = static_cast<int>(J.cols());
  const double largest = report.singular_values.size() ? report.singular_values[0] : 0.0;
  report.rank = 0;
  for (int i = 0; i < report.singular_values.size(); ++i)
    if (largest > 0.0 && report.singular_values[i] > tolerance * largest) ++report.rank;
  if (report.rank < n) {
    report.null_space = reduced_basis(report.V.rightCols(n - report.rank));
    for (int j = 0; j < report.null_space.cols(); ++j)
      report.combinations.push_back(combination_text(report.null_space.col(j), names));
  }
  return report;
}

std::string rank_message(const RankReport& report, int num_parameters, int num_poses) {
  const int defects = num_parameters - report.rank;
  std::string message = "rank-deficient, not solved: " + std::to_string(defects) + " of the " +
                        std::to_string(num_parameters) + " free parameter combinations cannot be identified from these " +
                        std::to_string(num_poses) + " poses (rank " + std::to_string(report.rank) + ")";
  if (6 * num_poses < num_parameters)
    message += "; " + std::to_string(num_poses) + " poses give only " + std::to_string(6 * num_poses) +
               " equations for " + std::to_string(num_parameters) + " parameters";
  message += "; first: " + report.combinations.front();
  message += ". Fix some parameters (free_parameters) or measure more poses spread in position and orientation";
  return message;
}

}  // namespace hexapod::detail
