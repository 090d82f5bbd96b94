// Files named after vehicles stay in the output folder whatever the SUMO ids hold: a
// run whose CAVs are "cav/0" and "../../../../ESCAPED" writes its BEV pictures as
// out/bev_<step>_<safe id>.png (before, the '/' made the picture's path a missing
// subfolder and the run failed at its first picture).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "coopsim/common/safe_name.hpp"
#include "run_test_util.hpp"

namespace coopsim::jobs {
namespace {
using namespace testing;
namespace fs = std::filesystem;

// Two vehicles on one urban_grid edge, ids taken from the route file as they are; the
// CAV is `cav` (a run pictures its first CAV only).
std::string hostile_ids_manifest(const std::string& dir, const std::string& cav) {
  std::ofstream(dir + "/hostile.rou.xml")
      << "<routes>\n  <route id=\"r\" edges=\"A0A1\"/>\n"
      << "  <vehicle id=\"cav/0\" route=\"r\" depart=\"0\"/>\n"
      << "  <vehicle id=\"../../../../ESCAPED\" route=\"r\" depart=\"0\" departPos=\"20\"/>\n"
      << "</routes>\n";
  std::ofstream(dir + "/hostile.sumocfg")
      << "<configuration><input>\n  <net-file value=\"" << COOPSIM_SOURCE_DIR
      << "/scenarios/urban_grid/urban_grid.net.xml\"/>\n"
      << "  <route-files value=\"hostile.rou.xml\"/>\n</input></configuration>\n";
  const std::string path = dir + "/hostile.yaml";
  std::ofstream(path) << "name: hostile_ids\nsumocfg: " << dir << "/hostile.sumocfg\n"
                      << "step_length_s: 0.1\nduration_steps: 100\nseed: 42\n"
                      << "cavs: {mode: ids, ids: ['" << cav << "']}\n"
                      << "lidar: {preset: vlp32}\n";
  return path;
}

TEST(VehicleIdFiles, HostileIdsWriteInsideTheOutputFolder) {
  for (const std::string id : {"cav/0", "../../../../ESCAPED"}) {
    RunConfig c = small_run("hostile_ids", 228, 12);
    const fs::path out = fs::path(c.out_dir) / "a" / "b" / "run";
    c.scenario = hostile_ids_manifest(c.out_dir, id);
    c.out_dir = out.string();
    c.png_frames = 1;
    c.method = "none";
    ASSERT_NO_THROW(run_embedded(c)) << id;
    std::set<std::string> pngs;
    for (const auto& e : fs::recursive_directory_iterator(out.parent_path().parent_path()))
      if (e.path().extension() == ".png") pngs.insert(fs::relative(e.path(), out).string());
    // png_frames 1: the middle step's picture, directly in out.
    EXPECT_EQ(pngs, (std::set<std::string>{"bev_6_" + safe_file_component(id) + ".png"})) << id;
  }
}

}  // namespace
}  // namespace coopsim::jobs
