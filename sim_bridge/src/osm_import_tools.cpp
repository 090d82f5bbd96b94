// The SUMO tools of `scenario import-osm` and the options that make an OSM extract a
// drivable city for cars: one function per tool, each with its own log in the output
// folder. Type maps are passed explicitly and XML validation is off, so the tools
// neither need SUMO_HOME's schemas nor try to fetch them from the web.
#include <cstdlib>
#include <iterator>
#include <sstream>

#include "coopsim/common/error.hpp"
#include "net_xml.hpp"
#include "osm_import_steps.hpp"
#include "scenario_gen_process.hpp"

namespace fs = std::filesystem;

namespace coopsim::sim_bridge::detail {

namespace {

const char* const kWhere = "scenario import-osm";

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

bool in_path(const std::string& exe) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  std::string d;
  while (std::getline(dirs, d, ':')) {
    std::error_code ec;
    const fs::path p = fs::path(d.empty() ? "." : d) / exe;
    if (fs::is_regular_file(p, ec)) return true;
  }
  return false;
}

std::string typemap(const ImportPaths& p, const char* file) {
  return (fs::path(p.sumo_home) / "data" / "typemap" / file).string();
}

std::string random_trips(const ImportPaths& p) {
  return (fs::path(p.sumo_home) / "tools" / "randomTrips.py").string();
}

// run_tool names the tool's command and log tail; the where adds the log's path.
void run(const std::vector<std::string>& argv, const std::string& tool, const ImportPaths& p) {
  run_tool(argv, p.log(tool), std::string(kWhere) + ": " + tool + " (log " + p.log(tool) + ")");
}

// argv of `exe --name=value ...`: one option per line in the callers, commented.
std::vector<std::string> with_options(const std::string& exe,
                                      const std::vector<std::string>& options) {
  std::vector<std::string> argv{exe};
  for (const std::string& o : options) argv.push_back("--" + o);
  return argv;
}

}  // namespace

void check_tools(const ImportPaths& p) {
  for (const char* exe : {"netconvert", "polyconvert", "python3"}) {
    if (!in_path(exe))
      throw Error(kWhere, std::string(exe) + " not found in PATH (install SUMO: sumo-tools)");
  }
  for (const std::string& f : {random_trips(p), typemap(p, "osmNetconvert.typ.xml"),
                               typemap(p, "osmPolyconvert.typ.xml")}) {
    if (!fs::is_regular_file(f)) throw Error(f, "not found (set SUMO_HOME to SUMO's share folder)");
  }
}

void run_netconvert(const std::string& osm_path, std::uint64_t seed, const ImportPaths& p) {
  run(with_options("netconvert",
                   {
                       "osm-files=" + osm_path,
                       "type-files=" + typemap(p, "osmNetconvert.typ.xml"),
                       "keep-edges.by-vclass=passenger",  // no footways, tracks, rails
                       "remove-edges.isolated=true",      // no islands trips cannot reach
                       "geometry.remove=true",            // merge straight chains of nodes
                       "roundabouts.guess=true",
                       "ramps.guess=true",
                       "junctions.join=true",  // one junction per dual-carriageway crossing
                       "junctions.corner-detail=5",
                       "tls.guess-signals=true",  // signals from highway=traffic_signals nodes
                       "tls.discard-simple=true",
                       "no-turnarounds=true",
                       "osm.elevation=false",  // flat world: the static world is 2D
                       "output.street-names=true",
                       "xml-validation=never",
                       "seed=" + std::to_string(seed),
                       "output-file=" + p.path(".net.xml"),
                   }),
      "netconvert", p);
}

void run_polyconvert(const std::string& osm_path, const ImportPaths& p) {
  run(with_options("polyconvert",
                   {
                       "osm-files=" + osm_path,
                       "net-file=" + p.path(".net.xml"),  // the net's projection and offset
                       "type-file=" + typemap(p, "osmPolyconvert.typ.xml"),
                       "osm.keep-full-type=true",  // building.house, ...: the reader's types
                       "xml-validation=never",
                       "output-file=" + p.path(".poly.xml"),
                   }),
      "polyconvert", p);
}

int run_random_trips(const TripsJob& j, const ImportPaths& p) {
  const std::string out = p.path("." + j.kind + ".trips.xml");
  const std::string routes = p.path("." + j.kind + ".rou.xml");  // --validate's by-product
  std::vector<std::string> argv = with_options(
      "python3", {
                     "net-file=" + p.path(".net.xml"),
                     "output-trip-file=" + out,
                     "route-file=" + routes,
                     "additional-files=" + p.path(".vtypes.add.xml"),  // vClass-aware routes
                     "validate",  // only trips duarouter can route
                     "seed=" + std::to_string(j.seed),
                     "begin=" + num(j.begin_s),
                     "end=" + num(j.end_s),
                     "period=" + num(j.period_s),
                     "prefix=" + j.kind,
                     "fringe-factor=" + num(j.fringe_factor),
                     "min-distance=" + num(j.min_distance_m),
                     "trip-attributes=type=\"mixed\" departLane=\"best\" departSpeed=\"max\"",
                 });
  argv.insert(argv.begin() + 1, random_trips(p));
  // randomTrips.py finds duarouter and sumolib through SUMO_HOME: set for it alone.
  argv.insert(argv.begin(), {"env", "SUMO_HOME=" + p.sumo_home});
  if (j.random_departpos) argv.push_back("--random-departpos");
  run(argv, "randomTrips." + j.kind, p);
  std::error_code ec;
  fs::remove(routes, ec);
  fs::remove(p.path("." + j.kind + ".rou.alt.xml"), ec);
  strip_header_comments(out);
  return drop_inline_vtypes(out);
}

int drop_inline_vtypes(const std::string& trips_path) {
  pugi::xml_document doc;
  const pugi::xml_parse_result r =
      doc.load_file(trips_path.c_str(), pugi::parse_default | pugi::parse_declaration);
  if (!r) throw Error(trips_path, std::string("malformed XML: ") + r.description());
  pugi::xml_node routes = doc.document_element();
  while (pugi::xml_node vt = routes.child("vType")) routes.remove_child(vt);
  const auto trips = routes.children("trip");
  if (!doc.save_file(trips_path.c_str(), "    ", pugi::format_default, pugi::encoding_utf8))
    throw Error(trips_path, "cannot write");
  return static_cast<int>(std::distance(trips.begin(), trips.end()));
}

}  // namespace coopsim::sim_bridge::detail
