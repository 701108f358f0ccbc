// Which error parameters a measurement can identify, and why the others
// cannot: analytic rules (Meggiolaro & Dubowsky) first, then a numeric rank
// check over random configurations for whatever no rule covers.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "kinegen/core/chain_model.hpp"
#include "kinegen/core/error_model.hpp"

namespace kinegen {

struct ErrorParameter {
  int index = 0;  // 0 .. 6(n+1)-1
  std::string name;
  int frame = 0;      // error frame E_frame
  int component = 0;  // ErrorComponent
  bool kept = true;
  // For an eliminated parameter: the rule ("revolute-axis", "prismatic-axis",
  // "last-frame-rotation", "tool-on-last-axes", "numeric-dependency"), a
  // sentence saying why, and its Jacobian column as a combination of other
  // columns: column(this) = sum coefficient * column(parameter). The parameters
  // named there identify eps_j* = eps_j + coefficient * eps_this.
  std::string rule;
  std::string explanation;
  std::string absorption;  // e.g. "eps_x5* = eps_x5 + 360 eps_s5", or "no effect"
  std::vector<std::pair<int, double>> absorbed_by;
  // The same column in terms of kept parameters only (least squares over the
  // sampled configurations; exact up to rounding).
  std::vector<std::pair<int, double>> in_kept;
};

struct IdentifiabilityReport {
  std::string robot;
  Measurement measurement = Measurement::Position;
  std::vector<ErrorParameter> parameters;  // all 6(n+1), in order
  std::vector<int> kept;                   // indices of the identifiable parameters
  int full_rank = 0;                       // numeric rank of the full scaled error Jacobian
  int configurations = 0;                  // random configurations stacked for the rank checks
  Eigen::VectorXd singular_values;         // of the scaled stacked matrix of kept columns
  double condition_number = 0;
};

// Throws std::invalid_argument when the check cannot be made reliable (a joint
// whose limits leave it no motion).
IdentifiabilityReport analyze_identifiability(const ChainModel& model, Measurement measurement, int configurations = 0,
                                              std::uint64_t seed = 1);

// The identification matrix of the kept columns stacked over configurations,
// scaled so that entries are dimensionless: rotation-parameter columns divided
// by the robot's reach, orientation rows multiplied by it.
Eigen::MatrixXd scaled_identification_matrix(const ChainModel& model, const IdentifiabilityReport& report,
                                             const std::vector<Eigen::VectorXd>& configurations);

// Observability indices of a scaled stacked identification matrix (m columns,
// L configurations), from its singular values s_1 >= ... >= s_m:
//   O1 = (s_1 ... s_m)^(1/m) / sqrt(L)   (D-optimal, Borm & Menq)
//   O2 = s_m / s_1                       (inverse condition number, Driels & Pathre)
//   O3 = s_m                             (minimum singular value, Nahvi)
//   O4 = s_m^2 / s_1                     (noise amplification, Nahvi & Hollerbach)
//   O5 = 1 / sum(1 / s_i^2)              (A-optimal, Sun & Hollerbach)
struct ObservabilityIndices {
  double o1 = 0, o2 = 0, o3 = 0, o4 = 0, o5 = 0;
};
ObservabilityIndices observability(const Eigen::MatrixXd& scaled_stacked, int configurations);
// The same from the information matrix A^T A of the stacked matrix A (its
// eigenvalues are the squared singular values; non-positive ones count as 1e-300).
ObservabilityIndices observability_of_information(const Eigen::MatrixXd& information, int configurations);

enum class ObservabilityIndex { O1, O2, O3, O4, O5 };
const char* to_string(ObservabilityIndex index);  // "O1", ...
double value_of(const ObservabilityIndices& indices, ObservabilityIndex index);

}  // namespace kinegen
