// libFuzzer target: sim_bridge's SUMO network reader (parse_net) on any text.
//
// parse_net is read_net after the file is in memory (read_net only adds the gzip /
// plain file read), so the text goes straight in. A net it returns must hold what its
// header promises: lanes with >= 2 points and edges whose lane indices are in range.
#include "coopsim/sim_bridge/net_model.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace coopsim;
  if (size > fuzz::kMaxInputBytes) return -1;
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::expect_ok_or_error([&] {
    const sim_bridge::RoadNet net = sim_bridge::parse_net(text, "fuzz.net.xml");
    if (net.lanes.empty()) std::abort();
    for (const auto& l : net.lanes) {
      if (l.shape.size() < 2 || !(l.width_m > 0.0)) std::abort();
    }
    for (const auto& e : net.edges) {
      for (int i : e.lanes) {
        if (i < 0 || static_cast<std::size_t>(i) >= net.lanes.size()) std::abort();
      }
    }
  });
  return 0;
}
