// The text files the generator writes itself: vTypes, buildings, .sumocfg, manifest.
// Fixed formatting (2 decimals) so output is reproducible byte for byte.
#include "scenario_gen_files.hpp"

#include <pugixml.hpp>

#include <cstdio>
#include <fstream>

#include "coopsim/common/error.hpp"

namespace coopsim::sim_bridge::detail {

namespace {

std::string num(double v, int decimals = 2) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw Error(path, "cannot write");
}

}  // namespace

void write_convoy_trips(const std::string& drawn, const std::string& out, int count,
                        double headway_s) {
  pugi::xml_document doc;
  if (!doc.load_file(drawn.c_str())) throw Error(drawn, "randomTrips wrote no readable trips");
  const pugi::xml_node trip = doc.child("routes").child("trip");
  if (!trip) throw Error(drawn, "randomTrips drew no trip for the CAV convoy");
  const std::string from = trip.attribute("from").value(), to = trip.attribute("to").value(),
                    via = trip.attribute("via").value();
  std::string text =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<!-- The CAV convoy: one route drawn by randomTrips.py, driven by every CAV. -->\n"
      "<routes>\n";
  for (int i = 0; i < count; ++i) {
    text += "    <trip id=\"cav" + std::to_string(i) + "\" depart=\"" + num(i * headway_s) +
            "\" from=\"" + from + "\" to=\"" + to + "\"" +
            (via.empty() ? std::string() : " via=\"" + via + "\"") +
            " type=\"car\" departLane=\"best\" departSpeed=\"max\"/>\n";
  }
  write_text(out, text + "</routes>\n");
}

std::string vtypes_xml() {
  // Sizes (length x width x height, m): typical EU vehicles; guiShape and vClass set
  // so SUMO's own models (lane permissions, emissions, GUI) treat them right.
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <vType id="car" vClass="passenger" guiShape="passenger" length="4.50" width="1.80" height="1.50" minGap="2.50" accel="2.6" decel="4.5" sigma="0.5" maxSpeed="50.00" color="0.8,0.8,0.8"/>
    <vTypeDistribution id="mixed">
        <vType id="mixed_car" vClass="passenger" guiShape="passenger" length="4.50" width="1.80" height="1.50" minGap="2.50" accel="2.6" decel="4.5" sigma="0.5" maxSpeed="50.00" probability="0.75"/>
        <vType id="van" vClass="delivery" guiShape="delivery" length="5.20" width="2.00" height="2.30" minGap="2.50" accel="2.0" decel="4.0" sigma="0.5" maxSpeed="40.00" probability="0.12"/>
        <vType id="truck" vClass="truck" guiShape="truck" length="12.00" width="2.50" height="3.60" minGap="3.00" accel="1.3" decel="4.0" sigma="0.5" maxSpeed="25.00" probability="0.08"/>
        <vType id="bus" vClass="bus" guiShape="bus" length="12.00" width="2.55" height="3.20" minGap="3.00" accel="1.2" decel="4.0" sigma="0.5" maxSpeed="25.00" probability="0.05"/>
    </vTypeDistribution>
</additional>
)";
}

void write_buildings(const std::string& path, const std::vector<Building>& buildings) {
  std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<additional>\n";
  for (const Building& b : buildings) {
    s += "    <poly id=\"" + b.id + "\" type=\"" + b.type +
         "\" color=\"150,95,60\" fill=\"1\" layer=\"-1.00\" shape=\"";
    for (size_t i = 0; i <= b.outline.size(); ++i) {  // closed ring, as polyconvert writes
      const Vec2 p = b.outline[i % b.outline.size()];
      s += (i ? " " : "") + num(p.x) + "," + num(p.y);
    }
    s += "\">\n        <param key=\"height\" value=\"" + num(b.height_m, 1) + "\"/>\n    </poly>\n";
  }
  s += "</additional>\n";
  write_text(path, s);
}

void write_sumocfg(const std::string& path, const SumocfgFiles& f, double step_s,
                   int duration_steps, std::uint64_t seed) {
  std::string routes, adds;
  for (const auto& r : f.route_files) routes += (routes.empty() ? "" : ",") + r;
  for (const auto& a : f.additional_files) adds += (adds.empty() ? "" : ",") + a;
  const std::string s = R"(<?xml version="1.0" encoding="UTF-8"?>
<configuration>
    <input>
        <net-file value=")" +
                        f.net_file + R"("/>
        <route-files value=")" +
                        routes + R"("/>
        <additional-files value=")" +
                        adds + R"("/>
    </input>
    <time>
        <begin value="0"/>
        <end value=")" + num(duration_steps * step_s, 1) +
                        R"("/>
        <step-length value=")" +
                        num(step_s, 3) + R"("/>
    </time>
    <processing>
        <collision.action value="warn"/>
        <collision.check-junctions value="true"/>
        <time-to-teleport value="120"/>
    </processing>
    <!-- Our files are generated and tested; validation would need SUMO_HOME's schemas. -->
    <xml-validation value="never"/>
    <xml-validation.routes value="never"/>
    <random_number>
        <seed value=")" +
                        std::to_string(seed) + R"("/>
    </random_number>
    <report>
        <no-step-log value="true"/>
    </report>
</configuration>
)";
  write_text(path, s);
}

void write_manifest(const std::string& path, const ManifestText& m) {
  std::string ids;
  for (const auto& id : m.cav_ids) ids += (ids.empty() ? "" : ", ") + id;
  const int d = m.duration_steps;
  std::string s =
      "# Scenario manifest (schema: "
      "sim_bridge/include/coopsim/sim_bridge/scenario_manifest.hpp).\n";
  s += "# " + m.description + "\n";
  s += "name: " + m.name + "\n";
  s += "sumocfg: " + m.sumocfg + "\n";
  s += "step_length_s: " + num(m.step_s, 3) + "\n";
  s += "duration_steps: " + std::to_string(d) + "\n";
  s += "seed: " + std::to_string(m.seed) + "\n";
  s += m.cav_ids.empty() ? std::string("cavs: {mode: count, count: 0}\n")
                         : "cavs: {mode: ids, ids: [" + ids + "]}\n";
  s += "lidar: {preset: hdl64}\n";
  s += "connectivity:\n"
       "  range_m: 70\n"
       "  max_partners: 4\n"
       "  loss: {model: bernoulli, p: 0.0}\n"
       "  latency_steps: 0\n"
       "  budget_bytes_per_step: 0\n"
       "  outages: []\n";
  s += "splits: {train: [0, " + std::to_string(d * 70 / 100) + "], val: [" +
       std::to_string(d * 70 / 100) + ", " + std::to_string(d * 85 / 100) + "], test: [" +
       std::to_string(d * 85 / 100) + ", " + std::to_string(d) + "]}\n";
  write_text(path, s);
}

}  // namespace coopsim::sim_bridge::detail
