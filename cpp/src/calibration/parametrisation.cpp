#include "calibration/parametrisation.hpp"

#include <algorithm>
#include <cmath>

#include "hexapod/errors.hpp"

namespace hexapod::detail {
namespace {

const char* const kAxis[3] = {".x", ".y", ".z"};

void add_point(std::vector<std::string>& names, const char* group, int leg) {
  for (const char* axis : kAxis) names.push_back(std::string(group) + "[" + std::to_string(leg) + "]" + axis);
}

bool matches(const std::string& name, const std::string& token) {
  if (token == "all" || name == token) return true;
  if (name.size() <= token.size() || name.compare(0, token.size(), token) != 0) return false;
  const char next = name[token.size()];
  return next == '[' || next == '.';  // "base_anchors" -> "base_anchors[0].x", "base_anchors[0]" -> ".x"
}

}  // namespace

std::vector<int> select_parameters(const std::vector<std::string>& names, const std::vector<std::string>& tokens) {
  std::vector<bool> chosen(names.size(), false);
  for (const std::string& raw : tokens) {
    const bool remove = !raw.empty() && raw[0] == '-';
    const std::string token = remove ? raw.substr(1) : raw;
    bool any = false;
    for (std::size_t j = 0; j < names.size(); ++j)
      if (matches(names[j], token)) chosen[j] = !remove, any = true;
    if (!any)
      throw InvalidOptions("free_parameters: '" + raw + "' names no parameter (use a name such as '" + names.front() +
                           "', a point such as '" + names.front().substr(0, names.front().size() - 2) +
                           "', a group such as 'length_offsets', or 'all'; '-' in front removes)");
  }
  std::vector<int> free;
  for (std::size_t j = 0; j < names.size(); ++j)
    if (chosen[j]) free.push_back(static_cast<int>(j));
  if (free.empty()) throw InvalidOptions("free_parameters: selects no parameter");
  return free;
}

// --- Stewart platform ---

std::vector<std::string> StewartParametrisation::names() {
  std::vector<std::string> names;
  for (int i = 0; i < kNumLegs; ++i) {
    add_point(names, "base_anchors", i);
    add_point(names, "platform_anchors", i);
    names.push_back("length_offsets[" + std::to_string(i) + "]");
  }
  return names;
}

Eigen::VectorXd StewartParametrisation::values(const StewartPlatform& model) {
  Eigen::VectorXd v(kCount);
  const StewartGeometry& g = model.geometry();
  for (int i = 0; i < kNumLegs; ++i) {
    v.segment<3>(kPerLeg * i) = g.base_anchors.col(i);
    v.segment<3>(kPerLeg * i + 3) = g.platform_anchors.col(i);
    v[kPerLeg * i + 6] = g.length_offsets[i];
  }
  return v;
}

StewartPlatform StewartParametrisation::build(const StewartPlatform& nominal, const Eigen::VectorXd& v) {
  StewartGeometry g = nominal.geometry();
  for (int i = 0; i < kNumLegs; ++i) {
    g.base_anchors.col(i) = v.segment<3>(kPerLeg * i);
    g.platform_anchors.col(i) = v.segment<3>(kPerLeg * i + 3);
    g.length_offsets[i] = v[kPerLeg * i + 6];
  }
  return StewartPlatform(g);
}

bool StewartParametrisation::readings(const StewartPlatform& model, const Pose& T, LegVector& q, ReadingJacobian& J) {
  J.setZero(kNumLegs, kCount);
  Anchors w;
  if (model.inverse_kinematics(T, q, w) == Status::InvalidInput) return false;
  for (int i = 0; i < kNumLegs; ++i) {
    // q_i = |t + R (p_i - tool) - b_i| + o_i: dq/db = -w, dq/dp = R^T w, dq/do = 1.
    if (!(w.col(i).squaredNorm() > 0.5)) return false;  // zero-length strut: no direction
    J.block<1, 3>(i, kPerLeg * i) = -w.col(i).transpose();
    J.block<1, 3>(i, kPerLeg * i + 3) = (T.rotation.transpose() * w.col(i)).transpose();
    J(i, kPerLeg * i + 6) = 1.0;
  }
  return q.allFinite();
}

bool StewartParametrisation::pose_jacobian(const StewartPlatform& model, const Pose& T, Matrix6d& J_q_x) {
  return model.jacobian(T, J_q_x) == Status::Ok;
}

double StewartParametrisation::scale(const StewartPlatform& model) {
  return std::max({model.base_anchors().cwiseAbs().maxCoeff(), model.platform_anchors().cwiseAbs().maxCoeff(),
                   model.max_length(), 1e-300});
}

// --- guideway hexapod ---

std::vector<std::string> GuidewayParametrisation::names() {
  std::vector<std::string> names;
  for (int i = 0; i < kNumLegs; ++i) {
    add_point(names, "guide_start", i);
    add_point(names, "guide_end", i);
    add_point(names, "platform_anchors", i);
    names.push_back("length_offsets[" + std::to_string(i) + "]");
  }
  names.push_back("strut_length");
  return names;
}

Eigen::VectorXd GuidewayParametrisation::values(const GuidewayHexapod& model) {
  Eigen::VectorXd v(kCount);
  const GuidewayGeometry& g = model.geometry();
  for (int i = 0; i < kNumLegs; ++i) {
    v.segment<3>(kPerLeg * i) = g.guide_start.col(i);
    v.segment<3>(kPerLeg * i + 3) = g.guide_end.col(i);
    v.segment<3>(kPerLeg * i + 6) = g.platform_anchors.col(i);
    v[kPerLeg * i + 9] = g.length_offsets[i];
  }
  v[kCount - 1] = g.strut_length;
  return v;
}

GuidewayHexapod GuidewayParametrisation::build(const GuidewayHexapod& nominal, const Eigen::VectorXd& v) {
  GuidewayGeometry g = nominal.geometry();
  for (int i = 0; i < kNumLegs; ++i) {
    g.guide_start.col(i) = v.segment<3>(kPerLeg * i);
    g.guide_end.col(i) = v.segment<3>(kPerLeg * i + 3);
    g.platform_anchors.col(i) = v.segment<3>(kPerLeg * i + 6);
    g.length_offsets[i] = v[kPerLeg * i + 9];
  }
  g.strut_length = v[kCount - 1];
  return GuidewayHexapod(g);
}

bool GuidewayParametrisation::readings(const GuidewayHexapod& model, const Pose& T, LegVector& s, ReadingJacobian& J) {
  J.setZero(kNumLegs, kCount);
  if (model.inverse_kinematics(T, s) == Status::InvalidInput || !s.allFinite()) return false;
  const GuidewayGeometry& geometry = model.geometry();
  const Anchors joints = model.slider_points(s);
  const double l = geometry.strut_length;
  for (int i = 0; i < kNumLegs; ++i) {
    // The geometric slider parameter s_g solves F = |A - P - s_g g|^2 - l^2 = 0 (g = E - P), so
    // ds_g/dtheta = -(dF/dtheta) / (dF/ds_g) with dF/ds_g = -2 v.g, v = A - B. The reading adds o / |g|.
    const Vector3d g = geometry.guide_end.col(i) - geometry.guide_start.col(i);
    const double length = model.guide_lengths()[i];
    const double sg = s[i] - geometry.length_offsets[i] / length;
    const Vector3d v = T.rotation * model.platform_anchors().col(i) + T.translation - joints.col(i);
    const double along = v.dot(g);
    if (!(std::abs(along) > 1e-12 * length * l)) return false;  // strut perpendicular to its guideway
    const Vector3d offset_term = geometry.length_offsets[i] * g / (length * length * length);
    J.block<1, 3>(i, kPerLeg * i) = (-(1.0 - sg) * v / along + offset_term).transpose();
    J.block<1, 3>(i, kPerLeg * i + 3) = (-sg * v / along - offset_term).transpose();
    J.block<1, 3>(i, kPerLeg * i + 6) = (T.rotation.transpose() * v / along).transpose();
    J(i, kPerLeg * i + 9) = 1.0 / length;
    J(i, kCount - 1) = -l / along;
  }
  return J.allFinite();
}

bool GuidewayParametrisation::pose_jacobian(const GuidewayHexapod& model, const Pose& T, Matrix6d& J_s_x) {
  if (model.jacobian(T, J_s_x) != Status::Ok) return false;  // du/dx in travel units
  for (int i = 0; i < kNumLegs; ++i) J_s_x.row(i) /= model.guide_lengths()[i];
  return true;
}

double GuidewayParametrisation::scale(const GuidewayHexapod& model) {
  const GuidewayGeometry& g = model.geometry();
  return std::max({g.guide_start.cwiseAbs().maxCoeff(), g.guide_end.cwiseAbs().maxCoeff(),
                   g.platform_anchors.cwiseAbs().maxCoeff(), g.strut_length, 1e-300});
}

}  // namespace hexapod::detail
