#include "kinegen/core/chain_model.hpp"

#include <algorithm>
#include <stdexcept>

#include "kinegen/codegen/enum_words.hpp"
#include "kinegen/codegen/so3.hpp"
#include "kinegen/core/error_model.hpp"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>

namespace kinegen {

namespace {

constexpr EnumWords<JointType, 2> kJointTypes = {{{JointType::Revolute, "revolute"}, {JointType::Prismatic, "prismatic"}}};
constexpr EnumWords<LengthUnit, 2> kLengthUnits = {{{LengthUnit::Millimetre, "mm"}, {LengthUnit::Metre, "m"}}};
constexpr EnumWords<AngleUnit, 2> kAngleUnits = {{{AngleUnit::Degree, "deg"}, {AngleUnit::Radian, "rad"}}};
constexpr EnumWords<IkPreference, 4> kIkPreferences = {{{IkPreference::ElbowUp, "elbow_up"},
                                                        {IkPreference::ElbowDown, "elbow_down"},
                                                        {IkPreference::WristNoFlip, "wrist_noflip"},
                                                        {IkPreference::WristFlip, "wrist_flip"}}};
constexpr EnumWords<DhConvention, 2> kDhConventions = {
    {{DhConvention::Standard, "standard_dh"}, {DhConvention::Modified, "modified_dh"}}};

}  // namespace

const char* to_string(JointType type) { return word_of(kJointTypes, type); }
const char* to_string(LengthUnit unit) { return word_of(kLengthUnits, unit); }
double metres_per_unit(LengthUnit unit) { return unit == LengthUnit::Millimetre ? 1e-3 : 1.0; }
const char* to_string(AngleUnit unit) { return word_of(kAngleUnits, unit); }
const char* to_string(IkPreference preference) { return word_of(kIkPreferences, preference); }
std::optional<IkPreference> ik_preference_from_string(const std::string& word) { return value_of(kIkPreferences, word); }
const char* to_string(DhConvention convention) { return word_of(kDhConventions, convention); }

SinCos exact_sincos(double angle_rad) {
  const double quarter = angle_rad / (M_PI / 2);
  const double k = std::round(quarter);
  if (std::abs(angle_rad - k * (M_PI / 2)) < 1e-12) {
    const int quadrant = static_cast<int>(((static_cast<long long>(k) % 4) + 4) % 4);
    static constexpr double kSin[4] = {0, 1, 0, -1};
    static constexpr double kCos[4] = {1, 0, -1, 0};
    return {kSin[quadrant], kCos[quadrant], true, quadrant};
  }
  return {std::sin(angle_rad), std::cos(angle_rad), false, 0};
}

Eigen::Isometry3d rot_x(double angle_rad) {
  const SinCos sc = exact_sincos(angle_rad);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() << 1, 0, 0, 0, sc.c, -sc.s, 0, sc.s, sc.c;
  return t;
}

Eigen::Isometry3d rot_y(double angle_rad) {
  const SinCos sc = exact_sincos(angle_rad);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() << sc.c, 0, sc.s, 0, 1, 0, -sc.s, 0, sc.c;
  return t;
}

Eigen::Isometry3d rot_z(double angle_rad) {
  const SinCos sc = exact_sincos(angle_rad);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() << sc.c, -sc.s, 0, sc.s, sc.c, 0, 0, 0, 1;
  return t;
}

Eigen::Isometry3d translation(double x, double y, double z) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() << x, y, z;
  return t;
}

Eigen::Vector3d rpy_of(const Eigen::Matrix3d& r) {
  // Near +-90 deg of pitch asin loses half the digits (a camera's optical frame seen from its link); atan2 keeps them.
  const double pitch = std::abs(r(2, 0)) < 0.999 ? std::asin(-r(2, 0)) : std::atan2(-r(2, 0), std::hypot(r(0, 0), r(1, 0)));
  if (std::abs(std::cos(pitch)) > 1e-9) return {std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))};
  return {0, pitch, std::atan2(-r(0, 1), r(1, 1))};
}

Eigen::Isometry3d xyz_rpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  return translation(xyz.x(), xyz.y(), xyz.z()) * rot_z(rpy.z()) * rot_y(rpy.y()) * rot_x(rpy.x());
}

double ChainModel::reach() const {
  double sum = base.translation().norm() + tool.translation().norm();
  for (const Joint& joint : joints) {
    sum += joint.before.translation().norm() + joint.after.translation().norm();
    if (joint.type == JointType::Prismatic) {
      sum += std::max(std::abs(joint.lower + joint.offset), std::abs(joint.upper + joint.offset));
    }
  }
  return sum > 0 ? sum : 1.0;
}

Eigen::VectorXd ChainModel::lower_limits() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints[i].lower;
  return v;
}

Eigen::VectorXd ChainModel::upper_limits() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints[i].upper;
  return v;
}

Eigen::VectorXd random_configuration(const ChainModel& model, std::mt19937_64& rng) {
  Eigen::VectorXd q(model.dof());
  for (int i = 0; i < model.dof(); ++i) {
    std::uniform_real_distribution<double> u(model.joints[i].lower, model.joints[i].upper);
    q[i] = u(rng);
  }
  return q;
}

Eigen::Isometry3d error_isometry(const double* e) { return to_isometry(error_transform(e)); }

Eigen::Matrix<double, 6, 1> error_parameters(const Eigen::Isometry3d& t) {
  const Eigen::Vector3d w = so3::log(t.linear());
  Eigen::Matrix<double, 6, 1> e;
  e << t.translation(), w.x(), w.z(), w.y();  // x, y, z, p (about x), r (about z), s (about y)
  return e;
}

void apply_errors(ChainModel& model, const Eigen::VectorXd& eps) {
  const int count = error_parameter_count(model.dof());
  if (eps.size() != count) {
    throw std::invalid_argument("robot '" + model.name + "' has " + std::to_string(count) + " error parameters, got " +
                                std::to_string(eps.size()));
  }
  Eigen::VectorXd total = eps;
  for (int k = 0; k <= model.dof(); ++k) {
    const Eigen::Isometry3d e = error_isometry(eps.data() + kErrorsPerFrame * k);
    Eigen::Isometry3d& target = k == 0 ? model.base : model.joints[k - 1].after;
    target = target * e;
    if (model.errors.size() == count) {
      // Errors already folded in: the frame's total error is old * new.
      total.segment<6>(kErrorsPerFrame * k) = error_parameters(error_isometry(model.errors.data() + kErrorsPerFrame * k) * e);
    }
  }
  model.errors = total;
}

Eigen::VectorXd errors_between(const ChainModel& from, const ChainModel& to) {
  if (from.dof() != to.dof()) {
    throw std::invalid_argument("the chains have " + std::to_string(from.dof()) + " and " + std::to_string(to.dof()) + " joints");
  }
  const int n = from.dof();
  for (int i = 0; i < n; ++i) {
    const Joint &a = from.joints[i], &b = to.joints[i];
    if (a.type != b.type || (a.axis - b.axis).norm() > 1e-12 || a.offset != b.offset) {
      throw std::invalid_argument("joint " + std::to_string(i + 1) + " (" + a.name + ") moves differently in the two chains");
    }
  }
  Eigen::VectorXd eps(error_parameter_count(n));
  auto set = [&](int k, const Eigen::Isometry3d& e) { eps.segment<kErrorsPerFrame>(kErrorsPerFrame * k) = error_parameters(e); };
  // from: base E_0 before_1 M_1 after_1 E_1 before_2 ... after_n E_n tool, each E_k chosen so that the products match.
  const Eigen::Isometry3d first_from = n > 0 ? from.joints[0].before : from.tool, first_to = n > 0 ? to.joints[0].before : to.tool;
  set(0, from.base.inverse() * to.base * first_to * first_from.inverse());
  for (int k = 1; k <= n; ++k) {
    const Eigen::Isometry3d next_from = k < n ? from.joints[k].before : from.tool, next_to = k < n ? to.joints[k].before : to.tool;
    set(k, from.joints[k - 1].after.inverse() * to.joints[k - 1].after * next_to * next_from.inverse());
  }
  return eps;
}

std::string identifier_of(std::string name) {
  for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? std::tolower(static_cast<unsigned char>(c)) : '_';
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) name = "urdf_" + name;
  return name;
}

ChainModel without_errors(const ChainModel& model) {
  ChainModel nominal = model;
  if (model.errors.size() != error_parameter_count(model.dof())) return nominal;
  for (int k = 0; k <= model.dof(); ++k) {
    Eigen::Isometry3d& frame = k == 0 ? nominal.base : nominal.joints[k - 1].after;
    frame = frame * error_isometry(model.errors.data() + kErrorsPerFrame * k).inverse();
  }
  nominal.errors = Eigen::VectorXd();
  return nominal;
}

std::string content_hash(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char ch : text) {
    h ^= ch;
    h *= 0x100000001b3ULL;
  }
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(h));
  return buffer;
}

namespace {

std::string number(double v, int digits) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, v == 0 ? 0.0 : v);  // -0 and 0 are the same geometry
  return buffer;
}
void append(std::string& text, double v) { text += number(v, 17) + " "; }
void append(std::string& text, const Eigen::Isometry3d& t) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) append(text, t.matrix()(r, c));
}

}  // namespace

std::string geometry_hash(const ChainModel& model) {
  std::string text = model.name + "\n" + to_string(model.length_unit) + "\n";
  append(text, model.base);
  append(text, model.tool);
  for (const Joint& j : model.joints) {
    text += "\n" + j.name + " " + to_string(j.type) + " ";
    append(text, j.before);
    for (int i = 0; i < 3; ++i) append(text, j.axis[i]);
    append(text, j.offset);
    append(text, j.after);
  }
  return content_hash(text);
}

std::string nominal_hash_of(const ChainModel& model) {
  return model.nominal_hash.empty() ? geometry_hash(model) : model.nominal_hash;
}

std::string nominal_mismatch(const ChainModel& nominal, const ChainModel& calibrated) {
  if (!calibrated.nominal_hash.empty() && calibrated.nominal_hash == nominal_hash_of(nominal)) return "";
  const auto quoted = [](const std::string& s) { return "'" + s + "'"; };
  if (calibrated.name != nominal.name) return "it is robot " + quoted(calibrated.name) + ", not " + quoted(nominal.name);
  if (calibrated.dof() != nominal.dof()) {
    return "it has " + std::to_string(calibrated.dof()) + " joints, not " + std::to_string(nominal.dof());
  }
  if (calibrated.length_unit != nominal.length_unit) {
    return std::string("its lengths are in ") + to_string(calibrated.length_unit) + ", not " + to_string(nominal.length_unit);
  }
  for (int i = 0; i < nominal.dof(); ++i) {
    const Joint &a = calibrated.joints[i], &b = nominal.joints[i];
    const std::string joint = "its joint " + std::to_string(i + 1);
    if (a.name != b.name) return joint + " is " + quoted(a.name) + ", not " + quoted(b.name);
    if (a.type != b.type) return joint + " is " + to_string(a.type) + ", not " + to_string(b.type);
  }
  if (calibrated.convention != nominal.convention) return "its DH convention differs";
  const auto row = [](const DhRow& r) {
    return "a " + number(r.a, 9) + " d " + number(r.d, 9) + " alpha " + number(r.alpha, 9) + " theta " + number(r.theta, 9);
  };
  for (std::size_t i = 0; calibrated.dh.size() == nominal.dh.size() && i < nominal.dh.size(); ++i) {
    if (row(calibrated.dh[i]) != row(nominal.dh[i])) {
      return "its DH row " + std::to_string(i + 1) + " is " + row(calibrated.dh[i]) + ", not " + row(nominal.dh[i]);
    }
  }
  // The identified errors leave a robot file's tool alone (E_n goes into the last joint).
  if (nominal.urdf_tip.empty() && calibrated.urdf_tip.empty() && calibrated.tool.matrix() != nominal.tool.matrix()) {
    return "its tool transform differs";
  }
  // A file that does not say which arm it was identified on (another tool's
  // calibrated URDF): the structure above is all there is to compare.
  if (calibrated.nominal_hash.empty()) return "";
  return "it was identified on another nominal arm (nominal_hash " + calibrated.nominal_hash + ", this robot's " +
         nominal_hash_of(nominal) + "): the base, tool or joint origins differ";
}

}  // namespace kinegen
