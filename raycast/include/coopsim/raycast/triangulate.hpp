#pragma once
// Ear-clipping triangulation of simple polygons (non-convex allowed, either winding).
// Used for road/terrain patches and building roofs.
#include <array>
#include <vector>

#include "coopsim/common/geometry.hpp"

namespace coopsim::raycast {

// Signed shoelace area (positive when counter-clockwise), m^2.
double signed_area_m2(const std::vector<Vec2>& polygon);

// Removes consecutive duplicates, a closing vertex equal to the first, and collinear
// vertices (they would produce zero-area ears).
std::vector<Vec2> clean_polygon(const std::vector<Vec2>& polygon);

// Triangles as index triples into `polygon`, counter-clockwise. A simple polygon of
// n vertices gives n - 2 triangles whose areas sum to |signed_area_m2|. A slightly
// self-intersecting outline still terminates (best effort, area may differ); fewer
// than three vertices gives no triangles.
std::vector<std::array<int, 3>> triangulate_polygon(const std::vector<Vec2>& polygon);

}  // namespace coopsim::raycast
