// Writes the dds_sample fuzz target's seed corpus: one sample per topic (two feature
// samples: fp16 and int8), built like the agents build them (quantize_features, the
// cell mask) and serialized with Cyclone's own CDR writer as a writer puts them on the
// wire (XCDR1 little-endian, padded to 4). Each seed is read back through the fuzz
// target's receive path and must validate, so the corpus starts from usable samples.
//   usage: fuzz_dds_seeds DIR
#include <cstdio>
#include <string>

#include "coopsim/comm/quantization.hpp"
#include "coopsim/comm/validation.hpp"
#include "dds_receive.hpp"

namespace {

using namespace coopsim::comm;

template <class Msg>
std::vector<std::uint8_t> serialize(const Msg& m) {
  using C = typename detail::DdsType<Msg>::C;
  C c{};
  detail::Scratch scratch;
  detail::to_c(m, c, scratch);
  dds_ostream_t os;
  dds_ostream_init(&os, 0, coopsim::fuzz::kXcdr1);
  dds_stream_write(&os, reinterpret_cast<const char*>(&c), detail::DdsType<Msg>::desc()->m_ops);
  const std::uint32_t padding = (4 - os.m_index % 4) % 4;
  std::vector<std::uint8_t> out = {0x00, 0x01, 0x00, static_cast<std::uint8_t>(padding)};
  out.insert(out.end(), os.m_buffer, os.m_buffer + os.m_index);
  out.insert(out.end(), padding, 0);
  dds_ostream_fini(&os);
  return out;
}

template <class Msg>
void write_seed(const std::string& dir, const std::string& name, Topic topic, const Msg& m) {
  const std::vector<std::uint8_t> payload = serialize(m);
  const auto back = coopsim::fuzz::receive<Msg>(payload.data(), payload.size());
  if (!back || validate(*back, ValidationContext{m.step, nullptr})) {
    std::fprintf(stderr, "fuzz_dds_seeds: %s does not read back as a valid sample\n", name.c_str());
    std::exit(1);
  }
  const std::string path = dir + "/" + name;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) {
    std::perror(path.c_str());
    std::exit(1);
  }
  const auto t = static_cast<std::uint8_t>(topic);
  std::fwrite(&t, 1, 1, f);
  std::fwrite(payload.data(), 1, payload.size(), f);
  std::fclose(f);
}

FeatureMsg features(Quantization kind) {
  FeatureMsg m;
  m.sender = "cav1";
  m.step = 42;
  m.sender_pose = {120.5, -33.25, 0.4, 1.2, -0.01};
  m.rows = m.cols = 16;
  m.cell_m = 0.8;
  m.origin_x_m = m.origin_y_m = -6.4;
  m.sampling_ratio = 0.5f;
  const std::vector<std::uint32_t> cells = {0, 5, 17, 64, 130, 255};
  const std::uint32_t channels = 4;
  std::vector<float> values;
  for (std::size_t i = 0; i < cells.size() * channels; ++i) values.push_back(0.25f * i - 2.0f);
  quantize_features(cells, values, channels, kind, m);
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_dds_seeds DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  WorldMsg w;
  w.step = 42;
  w.sim_time_s = 4.2;
  w.scenario = "urban_grid";
  w.method = "core";
  w.seed = 42;
  w.vehicles = {{"cav0", "cav", {10.0, 20.0, 0.0, 0.5, 0.0}, 12.5, 4.8, 1.9, 1.5, true},
                {"cav1", "cav", {30.0, 20.0, 0.1, 0.5, 0.01}, 11.0, 4.8, 1.9, 1.5, true},
                {"veh7", "passenger", {-5.0, 2.0, 0.0, -1.5, 0.0}, 8.0, 4.3, 1.8, 1.5, false}};
  write_seed(dir, "world", Topic::world, w);
  write_seed(dir, "features_fp16", Topic::features, features(Quantization::fp16));
  write_seed(dir, "features_int8", Topic::features, features(Quantization::int8));
  PerceptionMsg p;
  p.agent = "cav0";
  p.step = 42;
  p.boxes = {{1.0f, 2.0f, 0.8f, 4.5f, 1.9f, 1.6f, 0.3f, 0.9f},
             {-8.0f, 3.0f, 0.8f, 4.2f, 1.8f, 1.5f, -1.2f, 0.6f}};
  p.segmentation = {{1, 4, 4, {3, 5, 8}}, {2, 4, 4, {0, 16}}};
  p.partners_used = {"cav1"};
  p.bytes_in = 4096;
  p.bytes_out = 2048;
  p.timings = {{"voxelize", 1.5}, {"model", 30.25}};
  p.sensor_pose = {10.0, 20.0, 1.9, 0.5, 0.0};
  p.visible_ids = {"cav1", "veh7"};
  write_seed(dir, "perception", Topic::perception, p);
  write_seed(dir, "control", Topic::control, ControlMsg{"cav0", 42, 13.5});
  write_seed(dir, "ready", Topic::ready, ReadyMsg{"cav2", 42});
  PointsMsg pts;
  pts.agent = "cav0";
  pts.step = 42;
  pts.pose = {10.0, 20.0, 1.9, 0.5, 0.0};
  for (int i = 0; i < 8; ++i) {
    pts.x_m.push_back(1.0f + i);
    pts.y_m.push_back(-0.5f * i);
    pts.z_m.push_back(0.1f * i - 1.7f);
  }
  write_seed(dir, "points", Topic::points, pts);
  BoxesMsg b;
  b.agent = "cav1";
  b.step = 42;
  b.pose = {30.0, 20.0, 1.9, 0.5, 0.0};
  b.boxes = {{5.0f, 1.0f, 0.8f, 4.5f, 1.9f, 1.6f, 0.0f, 0.75f}};
  write_seed(dir, "boxes", Topic::boxes, b);
  return 0;
}
