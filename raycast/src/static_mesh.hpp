#pragma once
// Triangle soup of the static world with one semantic label per triangle, before it
// goes to Embree (kept separate so the geometry rules are testable on their own).
#include <cstdint>
#include <vector>

#include "coopsim/raycast/scene_input.hpp"

namespace coopsim::raycast {

struct LabelledMesh {
  std::vector<float> xyz;            // 3 floats per vertex
  std::vector<std::uint32_t> index;  // 3 per triangle
  std::vector<std::uint8_t> label;   // SemanticLabel per triangle

  std::size_t triangles() const { return label.size(); }
  std::uint32_t add_vertex(double x, double y, double z);
  void add_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c, SemanticLabel l);
};

// Ground (road/terrain polygons + terrain plane), markings and buildings as three
// meshes (each becomes one Embree geometry). Throws coopsim::Error on bad input.
struct StaticMeshes {
  LabelledMesh ground, markings, buildings;
  StaticSceneStats stats;
};

StaticMeshes build_static_meshes(const StaticWorld& world);

}  // namespace coopsim::raycast
