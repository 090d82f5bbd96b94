#include "convert.hpp"

#include <string>

namespace coopsim::comm::detail {

namespace {

char* borrow(const std::string& s) {
  return const_cast<char*>(s.c_str());
}

// Points a DDS sequence at a vector's storage without copying.
template <class Seq, class T>
void borrow(Seq& seq, const std::vector<T>& v) {
  seq._maximum = seq._length = static_cast<uint32_t>(v.size());
  seq._buffer = v.empty() ? nullptr : const_cast<T*>(v.data());
  seq._release = false;
}

template <class T, class Seq>
std::vector<T> copy_seq(const Seq& seq) {
  if (seq._length == 0 || seq._buffer == nullptr) return {};
  return std::vector<T>(seq._buffer, seq._buffer + seq._length);
}

std::string str(const char* s) {
  return s ? std::string(s) : std::string();
}

coopsim_dds_Pose pose_c(const WirePose& p) {
  return coopsim_dds_Pose{p.x_m, p.y_m, p.z_m, p.yaw_rad, p.pitch_rad};
}
WirePose pose_cpp(const coopsim_dds_Pose& p) {
  return WirePose{p.x_m, p.y_m, p.z_m, p.yaw_rad, p.pitch_rad};
}
coopsim_dds_Box box_c(const WireBox& b) {
  return coopsim_dds_Box{b.x_m, b.y_m, b.z_m, b.l_m, b.w_m, b.h_m, b.yaw_rad, b.score};
}
WireBox box_cpp(const coopsim_dds_Box& b) {
  return WireBox{b.x_m, b.y_m, b.z_m, b.l_m, b.w_m, b.h_m, b.yaw_rad, b.score};
}

void boxes_to_c(const std::vector<WireBox>& in, dds_sequence_coopsim_dds_Box& seq, Scratch& s) {
  s.boxes.clear();
  for (const auto& b : in) s.boxes.push_back(box_c(b));
  borrow(seq, s.boxes);
}
std::vector<WireBox> boxes_cpp(const dds_sequence_coopsim_dds_Box& seq) {
  std::vector<WireBox> out;
  out.reserve(seq._length);
  for (uint32_t i = 0; i < seq._length; ++i) out.push_back(box_cpp(seq._buffer[i]));
  return out;
}

}  // namespace

void to_c(const WorldMsg& m, coopsim_dds_World& c, Scratch& s) {
  c.step = m.step;
  c.sim_time_s = m.sim_time_s;
  s.vehicles.clear();
  for (const auto& v : m.vehicles) {
    s.vehicles.push_back(coopsim_dds_Vehicle{borrow(v.id), borrow(v.type), pose_c(v.pose),
                                             v.speed_mps, v.length_m, v.width_m, v.height_m,
                                             v.is_cav});
  }
  borrow(c.vehicles, s.vehicles);
  c.scenario = borrow(m.scenario);
  c.method = borrow(m.method);
  c.seed = m.seed;
}

void from_c(const coopsim_dds_World& c, WorldMsg& m) {
  m.step = c.step;
  m.sim_time_s = c.sim_time_s;
  m.vehicles.clear();
  m.vehicles.reserve(c.vehicles._length);
  for (uint32_t i = 0; i < c.vehicles._length; ++i) {
    const auto& v = c.vehicles._buffer[i];
    m.vehicles.push_back(VehicleState{str(v.id), str(v.type), pose_cpp(v.pose), v.speed_mps,
                                      v.length_m, v.width_m, v.height_m, v.is_cav});
  }
  m.scenario = str(c.scenario);
  m.method = str(c.method);
  m.seed = c.seed;
}

void to_c(const FeatureMsg& m, coopsim_dds_Features& c, Scratch&) {
  c.sender = borrow(m.sender);
  c.step = m.step;
  c.sender_pose = pose_c(m.sender_pose);
  c.rows = m.rows;
  c.cols = m.cols;
  c.cell_m = m.cell_m;
  c.origin_x_m = m.origin_x_m;
  c.origin_y_m = m.origin_y_m;
  c.channels = m.channels;
  c.sampling_ratio = m.sampling_ratio;
  c.quantization = static_cast<uint8_t>(m.quantization);
  borrow(c.scales, m.scales);
  borrow(c.cell_mask, m.cell_mask);
  borrow(c.values, m.values);
}

void from_c(const coopsim_dds_Features& c, FeatureMsg& m) {
  m.sender = str(c.sender);
  m.step = c.step;
  m.sender_pose = pose_cpp(c.sender_pose);
  m.rows = c.rows;
  m.cols = c.cols;
  m.cell_m = c.cell_m;
  m.origin_x_m = c.origin_x_m;
  m.origin_y_m = c.origin_y_m;
  m.channels = c.channels;
  m.sampling_ratio = c.sampling_ratio;
  // An unknown kind is kept as its raw value; validation rejects it.
  m.quantization = static_cast<Quantization>(c.quantization);
  m.scales = copy_seq<float>(c.scales);
  m.cell_mask = copy_seq<uint8_t>(c.cell_mask);
  m.values = copy_seq<uint8_t>(c.values);
}

void to_c(const PerceptionMsg& m, coopsim_dds_Perception& c, Scratch& s) {
  c.agent = borrow(m.agent);
  c.step = m.step;
  boxes_to_c(m.boxes, c.boxes, s);
  s.seg.clear();
  for (const auto& r : m.segmentation) {
    coopsim_dds_SegClass sc{};
    sc.class_id = r.class_id;
    sc.rows = r.rows;
    sc.cols = r.cols;
    borrow(sc.runs, r.runs);
    s.seg.push_back(sc);
  }
  borrow(c.segmentation, s.seg);
  s.strings.clear();
  for (const auto& p : m.partners_used) s.strings.push_back(borrow(p));
  borrow(c.partners_used, s.strings);
  c.bytes_in = m.bytes_in;
  c.bytes_out = m.bytes_out;
  s.timings.clear();
  for (const auto& t : m.timings)
    s.timings.push_back(coopsim_dds_StageTiming{borrow(t.stage), t.ms});
  borrow(c.timings, s.timings);
  c.sensor_pose = pose_c(m.sensor_pose);
  s.strings2.clear();
  for (const auto& id : m.visible_ids) s.strings2.push_back(borrow(id));
  borrow(c.visible_ids, s.strings2);
}

void from_c(const coopsim_dds_Perception& c, PerceptionMsg& m) {
  m.agent = str(c.agent);
  m.step = c.step;
  m.boxes = boxes_cpp(c.boxes);
  m.segmentation.clear();
  for (uint32_t i = 0; i < c.segmentation._length; ++i) {
    const auto& sc = c.segmentation._buffer[i];
    m.segmentation.push_back(
        SegmentationRle{sc.class_id, sc.rows, sc.cols, copy_seq<uint32_t>(sc.runs)});
  }
  m.partners_used.clear();
  for (uint32_t i = 0; i < c.partners_used._length; ++i) {
    m.partners_used.push_back(str(c.partners_used._buffer[i]));
  }
  m.bytes_in = c.bytes_in;
  m.bytes_out = c.bytes_out;
  m.timings.clear();
  for (uint32_t i = 0; i < c.timings._length; ++i) {
    m.timings.push_back(StageTiming{str(c.timings._buffer[i].stage), c.timings._buffer[i].ms});
  }
  m.sensor_pose = pose_cpp(c.sensor_pose);
  m.visible_ids.clear();
  for (uint32_t i = 0; i < c.visible_ids._length; ++i)
    m.visible_ids.push_back(str(c.visible_ids._buffer[i]));
}

void to_c(const ControlMsg& m, coopsim_dds_Control& c, Scratch&) {
  c.agent = borrow(m.agent);
  c.step = m.step;
  c.speed_mps = m.speed_mps;
}
void from_c(const coopsim_dds_Control& c, ControlMsg& m) {
  m.agent = str(c.agent);
  m.step = c.step;
  m.speed_mps = c.speed_mps;
}

void to_c(const ReadyMsg& m, coopsim_dds_Ready& c, Scratch&) {
  c.agent = borrow(m.agent);
  c.step = m.step;
}
void from_c(const coopsim_dds_Ready& c, ReadyMsg& m) {
  m.agent = str(c.agent);
  m.step = c.step;
}

void to_c(const PointsMsg& m, coopsim_dds_Points& c, Scratch&) {
  c.agent = borrow(m.agent);
  c.step = m.step;
  c.pose = pose_c(m.pose);
  borrow(c.x_m, m.x_m);
  borrow(c.y_m, m.y_m);
  borrow(c.z_m, m.z_m);
}
void from_c(const coopsim_dds_Points& c, PointsMsg& m) {
  m.agent = str(c.agent);
  m.step = c.step;
  m.pose = pose_cpp(c.pose);
  m.x_m = copy_seq<float>(c.x_m);
  m.y_m = copy_seq<float>(c.y_m);
  m.z_m = copy_seq<float>(c.z_m);
}

void to_c(const BoxesMsg& m, coopsim_dds_BoxList& c, Scratch& s) {
  c.agent = borrow(m.agent);
  c.step = m.step;
  c.pose = pose_c(m.pose);
  boxes_to_c(m.boxes, c.boxes, s);
}
void from_c(const coopsim_dds_BoxList& c, BoxesMsg& m) {
  m.agent = str(c.agent);
  m.step = c.step;
  m.pose = pose_cpp(c.pose);
  m.boxes = boxes_cpp(c.boxes);
}

}  // namespace coopsim::comm::detail
