#include "urdf_origin.hpp"

#include <cstdlib>
#include <sstream>

#include "kinegen/core/chain_model.hpp"

namespace kinegen::urdf_origin {

namespace {

// Three numbers separated by blanks, as urdfdom reads them; missing: zeros.
bool three_numbers(const char* text, Eigen::Vector3d& v) {
  v.setZero();
  if (!text) return true;
  std::istringstream in(text);
  std::string word;
  int count = 0;
  while (in >> word) {
    if (count == 3) return false;
    char* end = nullptr;
    v[count++] = std::strtod(word.c_str(), &end);
    if (end == word.c_str() || *end != '\0') return false;
  }
  return count == 3;
}

}  // namespace

Eigen::Isometry3d Origin::pose() const { return xyz_rpy(xyz, rpy); }

std::optional<Origin> read(const tinyxml2::XMLElement* joint) {
  Origin o;
  const tinyxml2::XMLElement* origin = joint ? joint->FirstChildElement("origin") : nullptr;
  if (!origin) return o;
  if (!three_numbers(origin->Attribute("xyz"), o.xyz) || !three_numbers(origin->Attribute("rpy"), o.rpy)) return std::nullopt;
  return o;
}

const tinyxml2::XMLElement* joint_element(const tinyxml2::XMLElement* robot, const std::string& name) {
  for (const auto* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
    const char* n = e->Attribute("name");
    if (n && name == n) return e;
  }
  return nullptr;
}

}  // namespace kinegen::urdf_origin
