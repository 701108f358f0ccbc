#include "kinegen/identification/identifiability.hpp"

#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

#include "kinegen/codegen/enum_words.hpp"
#include "kinegen/codegen/linalg.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"

namespace kinegen {

namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;

// A twist (v, w) as error-parameter coefficients in the order x, y, z, p, r, s.
Vector6 to_parameters(const Eigen::Vector3d& v, const Eigen::Vector3d& w) {
  Vector6 p;
  p << v.x(), v.y(), v.z(), w.x(), w.z(), w.y();
  return p;
}

struct Twist {
  Eigen::Vector3d v, w;
};

// A twist given in the frame A*T, expressed in frame A.
Twist to_parent(const Eigen::Isometry3d& T, const Twist& t) {
  const Eigen::Vector3d w = T.linear() * t.w;
  return {T.linear() * t.v - w.cross(T.translation()), w};
}
// A twist given in frame A, expressed in the frame A*T.
Twist to_child(const Eigen::Isometry3d& T, const Twist& t) {
  const Eigen::Matrix3d Rt = T.linear().transpose();
  return {Rt * (t.v + t.w.cross(T.translation())), Rt * t.w};
}

std::string format_coefficient(double c) {
  std::ostringstream s;
  s.precision(6);
  s << c;
  return s.str();
}

class Analysis {
 public:
  Analysis(const ChainModel& model, Measurement measurement) : model_(model), measurement_(measurement) {
    const int count = error_parameter_count(model.dof());
    for (int i = 0; i < count; ++i) {
      ErrorParameter p;
      p.index = i;
      p.name = error_parameter_name(i);
      p.frame = error_frame(i);
      p.component = error_component(i);
      parameters_.push_back(p);
    }
  }

  std::vector<ErrorParameter>& parameters() { return parameters_; }
  bool kept(int i) const { return parameters_[i].kept; }

  void eliminate(int i, const std::string& rule, const std::string& explanation, std::vector<std::pair<int, double>> absorbed_by) {
    ErrorParameter& p = parameters_[i];
    p.kept = false;
    p.rule = rule;
    std::erase_if(absorbed_by, [](const auto& term) { return std::abs(term.second) < 1e-12; });
    p.absorbed_by = std::move(absorbed_by);
    std::string combination;
    for (const auto& [j, c] : p.absorbed_by) {
      combination += (combination.empty() ? "" : ", ") + parameters_[j].name + "* = " + parameters_[j].name +
                     (c < 0 ? " - " : " + ") + (std::abs(c) == 1 ? "" : format_coefficient(std::abs(c)) + " ") + p.name;
    }
    p.absorption = combination.empty() ? "no effect" : combination;
    p.explanation = explanation + (combination.empty() ? "; it has no effect on the measurement" : "; absorbed as " + combination);
  }

  // Joint i's commuting twists, moved from E_{i-1} into E_i (rules 1 and 2).
  void joint_axis_rule(int i) {
    const Joint& joint = model_.joints[i];
    const bool revolute = joint.type == JointType::Revolute;
    std::vector<Twist> commuting;
    if (revolute) {
      commuting = {{joint.axis, Eigen::Vector3d::Zero()}, {Eigen::Vector3d::Zero(), joint.axis}};
    } else {
      commuting = {{Eigen::Vector3d::UnitX(), Eigen::Vector3d::Zero()},
                   {Eigen::Vector3d::UnitY(), Eigen::Vector3d::Zero()},
                   {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero()},
                   {Eigen::Vector3d::Zero(), joint.axis}};
    }
    // Rows: [coefficients on E_{i-1} | coefficients on E_i] of each commuting twist.
    Eigen::MatrixXd rows(commuting.size(), 12);
    for (std::size_t r = 0; r < commuting.size(); ++r) {
      const Twist before = to_parent(joint.before, commuting[r]);
      const Twist after = to_child(joint.after, commuting[r]);
      rows.row(r) << to_parameters(before.v, before.w).transpose(), to_parameters(after.v, after.w).transpose();
    }
    // Gauss-Jordan on the E_{i-1} half: each row gets one pivot parameter.
    std::vector<int> pivots;
    for (int r = 0; r < rows.rows(); ++r) {
      int pivot = -1;
      double best = 1e-9;
      for (int c = 0; c < 6; ++c) {
        if (std::find(pivots.begin(), pivots.end(), c) == pivots.end() && std::abs(rows(r, c)) > best) {
          best = std::abs(rows(r, c));
          pivot = c;
        }
      }
      if (pivot < 0) continue;  // cannot happen for a unit axis
      rows.row(r) /= rows(r, pivot);
      for (int o = 0; o < rows.rows(); ++o) {
        if (o != r) rows.row(o) -= rows(o, pivot) * rows.row(r);
      }
      pivots.push_back(pivot);
    }
    const int frame = i;  // E_{i-1} has index i-1 in 0-based joint numbering: joint i (0-based) follows E_i
    const char* kind = revolute ? "rotation" : "translation";
    for (int r = 0; r < static_cast<int>(pivots.size()); ++r) {
      const int eliminated = kErrorsPerFrame * frame + pivots[r];
      std::vector<std::pair<int, double>> absorbers;
      for (int c = 0; c < 6; ++c) {
        if (std::find(pivots.begin(), pivots.end(), c) == pivots.end()) {
          absorbers.push_back({kErrorsPerFrame * frame + c, -rows(r, c)});
        }
      }
      for (int c = 0; c < 6; ++c) absorbers.push_back({kErrorsPerFrame * (frame + 1) + c, rows(r, 6 + c)});
      const bool translation = pivots[r] < 3;
      std::ostringstream why;
      why << (translation ? "a translation" : "a rotation") << " of E" << frame << " "
          << (revolute ? (translation ? "along" : "about") : (translation ? "of any direction" : "about")) << " the axis of "
          << (revolute ? "revolute" : "prismatic") << " joint " << i + 1 << " commutes with the joint's " << kind << ", so frame "
          << frame + 1 << " absorbs it";
      eliminate(eliminated, revolute ? "revolute-axis" : "prismatic-axis", why.str(), absorbers);
    }
  }

  // Rules 3 and 4 (position measurements): rotations of an error frame whose
  // lever to the tool point is constant act as translations of that frame.
  void constant_lever_rule(int frame, const Eigen::Vector3d& lever, const std::string& rule, const std::string& why) {
    const int rotation_component[3] = {kErrP, kErrS, kErrR};  // about x, y, z
    for (int axis = 0; axis < 3; ++axis) {
      const int index = kErrorsPerFrame * frame + rotation_component[axis];
      if (!kept(index)) continue;
      const Eigen::Vector3d moved = Eigen::Vector3d::Unit(axis).cross(lever);
      std::vector<std::pair<int, double>> absorbers;
      for (int t = 0; t < 3; ++t) absorbers.push_back({kErrorsPerFrame * frame + t, moved[t]});
      eliminate(index, rule, why, absorbers);
    }
  }

  void apply_rules() {
    const int n = model_.dof();
    for (int i = 0; i < n; ++i) joint_axis_rule(i);
    if (measurement_ != Measurement::Position) return;
    const Eigen::Vector3d tool_point = model_.tool.translation();
    constant_lever_rule(n, tool_point, "last-frame-rotation",
                        "a position measurement sees a rotation of the last error frame only through the fixed "
                        "lever to the tool point");
    // Walking back from the tip: while the tool point lies on joint j's axis,
    // its position in frame j-1 is constant, so E_{j-1}'s rotations act as
    // translations (the seed's Eq. 4.4.4 for j = n; a spherical wrist with the
    // tool at its centre continues the cascade).
    Eigen::Vector3d point = tool_point;  // the tool point in frame j's coordinates
    for (int j = n - 1; j >= 0; --j) {
      const Joint& joint = model_.joints[j];
      if (joint.type != JointType::Revolute) break;
      const Eigen::Vector3d point_in_joint = joint.after * point;
      if (joint.axis.cross(point_in_joint).norm() > 1e-9 * model_.reach()) break;
      point = joint.before * point_in_joint;
      constant_lever_rule(j, point, "tool-on-last-axes",
                          "the tool point lies on the axis of joint " + std::to_string(j + 1) +
                              (j + 1 < n ? " (and of every joint after it)" : "") + ", so its lever from frame " +
                              std::to_string(j) + " is constant and a rotation of E" + std::to_string(j) +
                              " acts as a translation");
    }
  }

 private:
  const ChainModel& model_;
  Measurement measurement_;
  std::vector<ErrorParameter> parameters_;
};

Eigen::MatrixXd scaled_stack(const ChainModel& model, Measurement measurement, const std::vector<int>& columns,
                             const std::vector<Eigen::VectorXd>& configurations) {
  const int rows = measurement == Measurement::Position ? 3 : 6;
  const double reach = model.reach();
  Eigen::MatrixXd A(rows * configurations.size(), columns.size());
  for (std::size_t k = 0; k < configurations.size(); ++k) {
    Eigen::MatrixXd J = numeric::error_jacobian(model, configurations[k]).topRows(rows);
    if (rows == 6) J.bottomRows(3) *= reach;
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const int component = error_component(columns[c]);
      const bool rotation = component == kErrP || component == kErrR || component == kErrS;
      A.block(rows * k, c, rows, 1) = J.col(columns[c]) / (rotation ? reach : 1.0);
    }
  }
  return A;
}

int numeric_rank(const Eigen::MatrixXd& A) { return linalg::numeric_rank(A, 1e-9); }

void require_motion(const ChainModel& model) {
  for (int i = 0; i < model.dof(); ++i) {
    const Joint& j = model.joints[i];
    if (!(j.upper - j.lower > 1e-6)) {
      throw std::invalid_argument("robot '" + model.name + "': joint " + std::to_string(i + 1) + " (" + j.name +
                                  ") has limits [" + std::to_string(j.lower) + ", " + std::to_string(j.upper) +
                                  "] that leave it no motion, so which error parameters are identifiable cannot "
                                  "be decided numerically; give it a range");
    }
  }
}

// Columns are compared scaled (rotation columns divided by the reach); a
// coefficient found on the scaled columns converts back to parameter units.
double column_scale(const ChainModel& model, int index) {
  const int c = error_component(index);
  return c == kErrP || c == kErrR || c == kErrS ? model.reach() : 1.0;
}

Eigen::MatrixXd columns_of(const Eigen::MatrixXd& full, const std::vector<int>& columns) {
  Eigen::MatrixXd A(full.rows(), columns.size());
  for (std::size_t c = 0; c < columns.size(); ++c) A.col(c) = full.col(columns[c]);
  return A;
}

// Numeric stage: in parameter order, keep a column the rules kept only if it
// raises the rank; otherwise eliminate it, with the kept columns that absorb it.
std::vector<int> numeric_stage(const ChainModel& model, const Eigen::MatrixXd& full, int configurations, Analysis& analysis) {
  std::vector<int> kept;
  for (int i = 0; i < full.cols(); ++i) {
    if (!analysis.kept(i)) continue;
    std::vector<int> trial = kept;
    trial.push_back(i);
    if (numeric_rank(columns_of(full, trial)) == static_cast<int>(trial.size())) {
      kept = trial;
      continue;
    }
    const Eigen::VectorXd coefficients = linalg::PivotedQr(columns_of(full, kept)).solve(full.col(i));
    std::vector<std::pair<int, double>> absorbers;
    for (std::size_t c = 0; c < kept.size(); ++c) {
      if (std::abs(coefficients[c]) > 1e-9) {
        absorbers.push_back({kept[c], coefficients[c] * column_scale(model, i) / column_scale(model, kept[c])});
      }
    }
    analysis.eliminate(i, "numeric-dependency",
                       "its column is a linear combination of earlier kept columns over " + std::to_string(configurations) +
                           " random configurations (no analytic rule covers it)",
                       absorbers);
  }
  return kept;
}

}  // namespace

IdentifiabilityReport analyze_identifiability(const ChainModel& model, Measurement measurement, int configurations,
                                              std::uint64_t seed) {
  require_motion(model);
  const int count = error_parameter_count(model.dof());
  if (configurations <= 0) configurations = std::max(60, 2 * count);
  std::mt19937_64 rng(seed);
  std::vector<Eigen::VectorXd> qs;
  for (int k = 0; k < configurations; ++k) qs.push_back(random_configuration(model, rng));
  Analysis analysis(model, measurement);
  analysis.apply_rules();
  std::vector<int> all(count);
  for (int i = 0; i < count; ++i) all[i] = i;
  const Eigen::MatrixXd full = scaled_stack(model, measurement, all, qs);
  const std::vector<int> kept = numeric_stage(model, full, configurations, analysis);

  IdentifiabilityReport report;
  report.robot = model.name;
  report.measurement = measurement;
  report.kept = kept;
  report.configurations = configurations;
  report.full_rank = numeric_rank(full);
  const Eigen::MatrixXd K = columns_of(full, kept);
  const linalg::PivotedQr qr(K);
  for (ErrorParameter& p : analysis.parameters()) {  // how each eliminated column maps onto the kept ones
    if (p.kept) continue;
    const Eigen::VectorXd coefficients = qr.solve(full.col(p.index));
    for (std::size_t c = 0; c < kept.size(); ++c) {
      if (std::abs(coefficients[c]) > 1e-9) {
        p.in_kept.push_back({kept[c], coefficients[c] * column_scale(model, p.index) / column_scale(model, kept[c])});
      }
    }
  }
  report.parameters = std::move(analysis.parameters());
  report.singular_values = linalg::singular_values(K);
  report.condition_number = report.singular_values.size() && report.singular_values.tail(1)[0] > 0
                                ? report.singular_values[0] / report.singular_values.tail(1)[0]
                                : INFINITY;
  if (static_cast<int>(kept.size()) != report.full_rank) {
    throw std::logic_error("identifiability of '" + model.name + "': kept " + std::to_string(kept.size()) +
                           " columns but the full error Jacobian has rank " + std::to_string(report.full_rank));
  }
  return report;
}

Eigen::MatrixXd scaled_identification_matrix(const ChainModel& model, const IdentifiabilityReport& report,
                                             const std::vector<Eigen::VectorXd>& configurations) {
  return scaled_stack(model, report.measurement, report.kept, configurations);
}

namespace {

// From singular values s_1 >= ... >= s_m, given through their logarithms and
// squares so that the information-matrix form needs no square roots.
ObservabilityIndices indices(const Eigen::VectorXd& s, int configurations) {
  ObservabilityIndices o;
  const int m = static_cast<int>(s.size());
  if (m == 0 || configurations <= 0) return o;
  double log_product = 0, inverse_squares = 0;
  for (int i = 0; i < m; ++i) {
    log_product += std::log(s[i]);
    inverse_squares += 1.0 / (s[i] * s[i]);
  }
  o.o1 = std::exp(log_product / m) / std::sqrt(static_cast<double>(configurations));
  o.o2 = s[m - 1] / s[0];
  o.o3 = s[m - 1];
  o.o4 = s[m - 1] * s[m - 1] / s[0];
  o.o5 = 1.0 / inverse_squares;
  return o;
}

}  // namespace

ObservabilityIndices observability(const Eigen::MatrixXd& scaled_stacked, int configurations) {
  return indices(linalg::singular_values(scaled_stacked), configurations);
}

ObservabilityIndices observability_of_information(const Eigen::MatrixXd& information, int configurations) {
  const Eigen::VectorXd l = linalg::symmetric_eigenvalues(information);
  return indices(l.reverse().array().max(1e-300).sqrt().matrix(), configurations);
}

namespace {

constexpr EnumWords<ObservabilityIndex, 5> kIndices = {{{ObservabilityIndex::O1, "O1"},
                                                        {ObservabilityIndex::O2, "O2"},
                                                        {ObservabilityIndex::O3, "O3"},
                                                        {ObservabilityIndex::O4, "O4"},
                                                        {ObservabilityIndex::O5, "O5"}}};

}  // namespace

const char* to_string(ObservabilityIndex index) { return word_of(kIndices, index); }

double value_of(const ObservabilityIndices& o, ObservabilityIndex index) {
  switch (index) {
    case ObservabilityIndex::O1: return o.o1;
    case ObservabilityIndex::O2: return o.o2;
    case ObservabilityIndex::O3: return o.o3;
    case ObservabilityIndex::O4: return o.o4;
    case ObservabilityIndex::O5: return o.o5;
  }
  return 0;
}

}  // namespace kinegen
