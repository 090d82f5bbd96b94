#include "coopsim/sim_bridge/seg_vehicles_file.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "coopsim/common/error.hpp"

namespace coopsim::sim_bridge {

std::vector<VehicleBox> read_vehicle_boxes(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path, "cannot open vehicles file");
  std::vector<VehicleBox> out;
  std::string line;
  for (int ln = 1; std::getline(in, line); ++ln) {
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    for (char& c : line) {
      if (c == ',') c = ' ';
    }
    std::istringstream fields(line);
    std::vector<double> v;
    std::string tok;
    bool bad = false;
    while (fields >> tok) {
      char* end = nullptr;
      const double x = std::strtod(tok.c_str(), &end);
      if (end == tok.c_str() || *end != '\0' || !std::isfinite(x)) bad = true;
      v.push_back(x);
    }
    if (v.empty() && !bad) continue;
    const std::string where = path + ":" + std::to_string(ln);
    if (bad || v.size() < 5 || v.size() > 6) {
      throw Error(where, "expected 'x_m y_m yaw_deg length_m width_m [height_m]'");
    }
    if (v[3] <= 0 || v[4] <= 0 || (v.size() > 5 && v[5] <= 0))
      throw Error(where, "sizes must be > 0");
    VehicleBox b;
    b.pose.x_m = v[0];
    b.pose.y_m = v[1];
    b.pose.yaw_rad = deg_to_rad(v[2]);
    b.length_m = v[3];
    b.width_m = v[4];
    b.height_m = v.size() > 5 ? v[5] : 1.5;
    out.push_back(b);
  }
  return out;
}

}  // namespace coopsim::sim_bridge
