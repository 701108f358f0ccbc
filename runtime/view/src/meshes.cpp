#include "meshes.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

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

void add_meshes(Scene& scene) {
  constexpr std::uintmax_t kMaxBytes = 64u << 20;  // all meshes together
  std::uintmax_t total = 0;
  for (const UrdfMesh& m : urdf_chain_meshes(scene.nominal)) {
    std::string extension = fs::path(m.filename).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
    const std::string what = fmt::format("mesh {} (link {})", m.filename, m.link);
    std::error_code error;
    const std::uintmax_t size = m.path.empty() ? 0 : fs::file_size(m.path, error);
    std::ifstream in(m.path, std::ios::binary);
    std::string why;
    if (extension != ".stl" && extension != ".dae") why = "not STL or COLLADA";
    else if (m.path.empty()) why = "file not found";
    else if (!in || error) why = "cannot be read";
    else if (total + size > kMaxBytes) why = fmt::format("the meshes pass {} MiB", kMaxBytes >> 20);
    if (!why.empty()) {
      scene.notes.push_back(what + ": " + why + "; its link is drawn as a cylinder");
      continue;
    }
    std::stringstream bytes;
    bytes << in.rdbuf();
    if (const std::string problem = mesh_problem(extension, bytes.str()); !problem.empty()) {
      scene.notes.push_back(what + ": " + problem + "; its link is drawn as a cylinder");
      continue;
    }
    total += size;
    scene.meshes.push_back({m.frame, m.origin, m.scale, extension.substr(1), m.filename, bytes.str()});
  }
}

}  // namespace kinegen::view
