#include "coopsim/sim_bridge/trace_writer.hpp"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "coopsim/common/error.hpp"

namespace coopsim::sim_bridge {

namespace {

// CSV fields are SUMO ids; quote them only when they would break the row.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

TraceWriter::TraceWriter(const std::string& path) : path_(path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".csv") {
    csv_ = true;
  } else if (ext == ".jsonl" || ext == ".json") {
    csv_ = false;
  } else {
    throw Error(path, "trace: expected a .csv or .jsonl file name");
  }
  file_ = std::fopen(path.c_str(), "w");
  if (file_ == nullptr)
    throw Error(path, std::string("trace: cannot open: ") + std::strerror(errno));
  if (csv_) {
    std::fputs(
        "step,time_s,id,type,x_m,y_m,z_m,yaw_rad,pitch_rad,speed_mps,length_m,width_m,height_m,"
        "lane,is_cav\n",
        file_);
  }
}

TraceWriter::~TraceWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

void TraceWriter::write(const WorldState& w) {
  for (const auto& v : w.vehicles) {
    const Pose& p = v.box.pose;
    if (csv_) {
      std::fprintf(file_, "%lld,%.3f,%s,%s,%.4f,%.4f,%.4f,%.6f,%.6f,%.4f,%.3f,%.3f,%.3f,%s,%d\n",
                   static_cast<long long>(w.step), w.sim_time_s, csv_field(v.id).c_str(),
                   csv_field(v.type_id).c_str(), p.x_m, p.y_m, p.z_m, p.yaw_rad, p.pitch_rad,
                   v.speed_mps, v.box.length_m, v.box.width_m, v.box.height_m,
                   csv_field(v.lane_id).c_str(), v.is_cav ? 1 : 0);
    } else {
      const nlohmann::json j = {{"step", w.step},
                                {"time_s", w.sim_time_s},
                                {"id", v.id},
                                {"type", v.type_id},
                                {"x_m", p.x_m},
                                {"y_m", p.y_m},
                                {"z_m", p.z_m},
                                {"yaw_rad", p.yaw_rad},
                                {"pitch_rad", p.pitch_rad},
                                {"speed_mps", v.speed_mps},
                                {"length_m", v.box.length_m},
                                {"width_m", v.box.width_m},
                                {"height_m", v.box.height_m},
                                {"lane", v.lane_id},
                                {"is_cav", v.is_cav}};
      std::fputs(j.dump().c_str(), file_);
      std::fputc('\n', file_);
    }
    ++rows_;
  }
  if (std::fflush(file_) != 0)
    throw Error(path_, std::string("trace: write failed: ") + std::strerror(errno));
}

}  // namespace coopsim::sim_bridge
