#include "kinegen/io/urdf_visuals.hpp"

#include <urdf_parser/urdf_parser.h>

#include <filesystem>

#include "urdf_chain.hpp"

namespace kinegen {

namespace {

namespace fs = std::filesystem;

Eigen::Isometry3d isometry(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return t;
}

// The file a mesh filename names, or why there is none (UrdfMesh::problem).
struct Found {
  std::string path, problem;
};

Found regular_file(const fs::path& p) {
  std::error_code error;
  if (fs::is_regular_file(p, error)) return {p.string(), ""};
  return {"", fs::exists(p, error) ? "not a regular file" : "file not found"};
}

Found resolve(const std::string& filename, const fs::path& folder) {
  const std::string package = "package://", file = "file://";
  if (filename.rfind(package, 0) != 0) {
    return regular_file(filename.rfind(file, 0) == 0 ? fs::path(filename.substr(file.size())) : folder / filename);
  }
  const fs::path rest = fs::path(filename.substr(package.size())).lexically_normal();
  if (rest.empty() || rest.is_absolute() || *rest.begin() == "..") return {"", "leaves its package"};
  const fs::path inside = rest.lexically_relative(*rest.begin());
  if (inside.empty() || *inside.begin() == "..") return {"", "leaves its package"};
  std::error_code error;
  Found found{"", "file not found"};
  for (fs::path d = fs::absolute(folder, error); !d.empty(); d = d.parent_path()) {
    for (const fs::path& candidate : {d / rest, d.filename() == *rest.begin() ? d / inside : fs::path()}) {
      if (candidate.empty() || !fs::exists(candidate, error)) continue;
      found = regular_file(candidate);
      if (!found.path.empty()) return found;
    }
    if (d == d.parent_path()) break;
  }
  return found;
}

void add_link(std::vector<UrdfMesh>& out, const urdf::Link& link, int frame, const Eigen::Isometry3d& offset,
              const fs::path& folder) {
  for (const auto& visual : link.visual_array) {
    if (!visual || !visual->geometry || visual->geometry->type != urdf::Geometry::MESH) continue;
    const auto& mesh = static_cast<const urdf::Mesh&>(*visual->geometry);
    UrdfMesh m;
    m.frame = frame;
    m.origin = offset * isometry(visual->origin);
    m.scale = Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z);
    m.link = link.name;
    m.filename = mesh.filename;
    const Found found = resolve(mesh.filename, folder);
    m.path = found.path;
    m.problem = found.problem;
    out.push_back(m);
  }
}

}  // namespace

std::vector<UrdfMesh> urdf_chain_meshes(const ChainModel& model) {
  std::vector<UrdfMesh> out;
  if (model.urdf_base.empty() || model.urdf_tip.empty()) return out;
  const urdf::ModelInterfaceSharedPtr urdf_model = parse_urdf_quietly(model.source_text);
  if (!urdf_model) return out;
  const fs::path folder = fs::path(model.source_path).parent_path();
  add_link(out, *urdf_model->getLink(model.urdf_base), 0, Eigen::Isometry3d::Identity(), folder);
  int frame = 0;
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();  // the link in its chain frame
  for (const auto& joint : chain_joints(*urdf_model, UrdfLines{}, model.urdf_base, model.urdf_tip, model.source_path)) {
    if (joint->type == urdf::Joint::FIXED) {
      offset = offset * isometry(joint->parent_to_joint_origin_transform);
    } else {
      ++frame;
      offset = Eigen::Isometry3d::Identity();
    }
    add_link(out, *urdf_model->getLink(joint->child_link_name), frame, offset, folder);
  }
  return out;
}

}  // namespace kinegen
