// A URDF chain's visual meshes into a scene (scene.cpp's scene_of).
#pragma once

#include <cstdint>
#include <string>

#include "kinegen/view/page.hpp"

namespace kinegen::view {

inline constexpr std::uintmax_t kMaxMeshBytes = 64u << 20;  // all meshes of a page together

// Why `bytes` are not an STL (format ".stl") or COLLADA (".dae") file the page can draw; empty when they are.
std::string mesh_problem(const std::string& format, const std::string& bytes);

// The meshes of scene.nominal (a URDF's) that can be read, into scene.meshes;
// each one that cannot is named in scene.notes, and its link keeps its cylinder.
void add_meshes(Scene& scene);

}  // namespace kinegen::view
