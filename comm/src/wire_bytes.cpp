// Wire sizes of every message (see validation.hpp). Field order follows the IDL.
#include "cdr_size.hpp"
#include "coopsim/comm/validation.hpp"

namespace coopsim::comm {

using detail::CdrSize;

size_t wire_bytes(const FeatureMsg& m) {
  CdrSize s;
  s.str(m.sender).prim(8).pose().prim(4, 2).prim(8, 3).prim(4, 2).prim(1);
  s.seq(4, m.scales.size()).seq(1, m.cell_mask.size()).seq(1, m.values.size());
  return s.bytes();
}

size_t wire_bytes(const WorldMsg& m) {
  CdrSize s;
  s.prim(8).prim(8).prim(4);
  for (const auto& v : m.vehicles) s.str(v.id).str(v.type).pose().prim(8, 4).prim(1);
  s.str(m.scenario).str(m.method).prim(8);
  return s.bytes();
}

size_t wire_bytes(const PerceptionMsg& m) {
  CdrSize s;
  s.str(m.agent).prim(8).prim(4).prim(4, 8 * m.boxes.size());
  s.prim(4);
  for (const auto& r : m.segmentation) s.prim(1).prim(4, 2).seq(4, r.runs.size());
  s.prim(4);
  for (const auto& p : m.partners_used) s.str(p);
  s.prim(8, 2).prim(4);
  for (const auto& t : m.timings) s.str(t.stage).prim(8);
  s.pose().prim(4);
  for (const auto& id : m.visible_ids) s.str(id);
  return s.bytes();
}

size_t wire_bytes(const ControlMsg& m) {
  return CdrSize().str(m.agent).prim(8).prim(8).bytes();
}

size_t wire_bytes(const ReadyMsg& m) {
  return CdrSize().str(m.agent).prim(8).bytes();
}

size_t wire_bytes(const PointsMsg& m) {
  CdrSize s;
  s.str(m.agent).prim(8).pose().seq(4, m.x_m.size()).seq(4, m.y_m.size()).seq(4, m.z_m.size());
  return s.bytes();
}

size_t wire_bytes(const BoxesMsg& m) {
  CdrSize s;
  s.str(m.agent).prim(8).pose().prim(4).prim(4, 8 * m.boxes.size());
  return s.bytes();
}

}  // namespace coopsim::comm
