#include "meshes.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>

#include "kinegen/io/urdf_visuals.hpp"

namespace kinegen::view {

namespace fs = std::filesystem;

std::string mesh_problem(const std::string& format, const std::string& bytes) {
  if (format == ".dae") return bytes.find("<COLLADA") == std::string::npos ? "not a COLLADA file (no <COLLADA> element)" : "";
  if (bytes.size() >= 84) {  // binary STL: an 80-byte header, a triangle count, 50 bytes a triangle
    std::uint32_t count = 0;
    for (int i = 0; i < 4; ++i) count |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[80 + i])) << (8 * i);
    if (count > 0 && 84 + 50 * static_cast<std::uint64_t>(count) == bytes.size()) return "";
  }
  const std::size_t start = bytes.find_first_not_of(" \t\r\n");
  const bool ascii = start != std::string::npos && bytes.compare(start, 5, "solid") == 0 &&
                     bytes.find("facet") != std::string::npos && bytes.find("endsolid") != std::string::npos;
  return ascii ? "" : "not an STL file (neither binary with a matching triangle count nor ASCII solid ... endsolid)";
}

namespace {

// The mesh's bytes, at most `budget` of them; empty with the reason in `why` otherwise.
std::string read_mesh(const UrdfMesh& m, const std::string& extension, std::uintmax_t budget, std::string& why) {
  if (extension != ".stl" && extension != ".dae") {
    why = "not STL or COLLADA";
    return "";
  }
  if (m.path.empty()) {
    why = m.problem;
    return "";
  }
  std::ifstream in(m.path, std::ios::binary);
  std::string bytes(static_cast<std::size_t>(std::min<std::uintmax_t>(budget, 1u << 20)) + 1, '\0');
  std::size_t size = 0;
  while (in && size <= budget) {
    if (size == bytes.size()) bytes.resize(static_cast<std::size_t>(std::min<std::uintmax_t>(2 * bytes.size(), budget + 1)));
    in.read(bytes.data() + size, static_cast<std::streamsize>(bytes.size() - size));
    size += static_cast<std::size_t>(in.gcount());
  }
  if (!in.eof()) {
    why = size > budget ? fmt::format("the meshes together pass {} MiB", kMaxMeshBytes >> 20) : "cannot be read";
    return "";
  }
  bytes.resize(size);
  why = mesh_problem(extension, bytes);
  return why.empty() ? bytes : "";
}

}  // namespace

void add_meshes(Scene& scene) {
  if (scene.nominal.urdf_loop) return;  // a loop's way is not a chain of the URDF: drawn as cylinders, the tree around it too
  std::uintmax_t total = 0;
  const std::vector<UrdfMesh> meshes = urdf_chain_meshes(scene.nominal);
  for (const UrdfMesh& m : meshes) {
    std::string extension = fs::path(m.filename).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
    std::string why;
    std::string bytes = read_mesh(m, extension, kMaxMeshBytes - total, why);
    if (!why.empty()) {
      scene.notes.push_back(fmt::format("mesh {} (link {}): {}; its link is drawn as a cylinder", m.filename, m.link, why));
      continue;
    }
    total += bytes.size();
    scene.meshes.push_back({m.frame, m.origin, m.scale, extension.substr(1), m.filename, std::move(bytes)});
  }
  if (!meshes.empty())
    scene.notes.push_back(fmt::format("{} of the {} URDF visual meshes embedded", scene.meshes.size(), meshes.size()));
}

}  // namespace kinegen::view
