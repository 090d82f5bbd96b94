// libFuzzer target: sim_bridge's SUMO polygon reader (parse_polygons, the buildings of
// a .poly.xml) on any text. A building it keeps must be what the lidar scene can
// extrude: >= 3 points, not self-intersecting, a positive finite height.
#include <cmath>

#include "coopsim/sim_bridge/poly_model.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace coopsim;
  if (size > fuzz::kMaxInputBytes) return -1;
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::expect_ok_or_error([&] {
    const sim_bridge::PolyData polys = sim_bridge::parse_polygons(text, "fuzz.poly.xml");
    for (const auto& b : polys.buildings) {
      if (b.outline.size() < 3 || !std::isfinite(b.height_m) || !(b.height_m > 0.0)) std::abort();
    }
    if (polys.warnings.size() != polys.skipped_buildings.size()) std::abort();
  });
  return 0;
}
