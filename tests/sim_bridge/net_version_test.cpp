// Networks from a newer SUMO fail early, in one line naming both versions: the real
// scenarios/tests/bridge.net.xml (netconvert 1.15.0, <net version="1.9">) with its
// versions rewritten as a newer netconvert writes them.
#include <gtest/gtest.h>
#include <zlib.h>

#include <fstream>
#include <regex>

#include "coopsim/common/error.hpp"
#include "coopsim/sim_bridge/net_version.hpp"
#include "coopsim/sim_bridge/scenario_manifest.hpp"
#include "coopsim/sim_bridge/static_world.hpp"
#include "coopsim/test_support/files.hpp"
#include "coopsim/test_support/paths.hpp"
#include "coopsim/test_support/temp_dir.hpp"

using namespace coopsim;
using namespace coopsim::sim_bridge;

namespace {

const SumoVersion k1_15{1, 15, 0};

std::string bridge_net() {
  return test_support::read_bytes(test_support::source_dir() + "/scenarios/tests/bridge.net.xml");
}

// bridge.net.xml as written by `generator` (netconvert header) in format `format`;
// an empty generator drops the header comment's version.
std::string rewritten(const std::string& generator, const std::string& format) {
  std::string s = bridge_net();
  s = std::regex_replace(s, std::regex("<net version=\"1\\.9\""),
                         "<net version=\"" + format + "\"");
  s = std::regex_replace(s, std::regex("netconvert Version 1\\.15\\.0"),
                         generator.empty() ? "netconvert" : "netconvert Version " + generator);
  return s;
}

std::string write(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string error_of(const std::string& path, const SumoVersion& installed) {
  try {
    check_net_version(path, installed);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(NetVersion, ParsesReleaseAndDeveloperVersions) {
  const auto a = parse_sumo_version("1.15.0");
  ASSERT_TRUE(a);
  EXPECT_EQ(to_string(*a), "1.15.0");
  EXPECT_EQ(to_string(*parse_sumo_version("1.9")), "1.9.0");
  EXPECT_EQ(to_string(*parse_sumo_version("v1_20_0+0123-abcdef")), "1.20.0");
  EXPECT_FALSE(parse_sumo_version("unknown"));
  EXPECT_TRUE(parse_sumo_version("1.20")->newer_minor_than(k1_15));
  EXPECT_FALSE(parse_sumo_version("1.15.3")->newer_minor_than(k1_15));
  EXPECT_FALSE(parse_sumo_version("1.9")->newer_minor_than(k1_15));
  EXPECT_TRUE(parse_sumo_version("2.0")->newer_minor_than(k1_15));
}

TEST(NetVersion, ReadsTheHeadOfTheRealNet) {
  const NetWriter w =
      read_net_writer(test_support::source_dir() + "/scenarios/tests/bridge.net.xml");
  ASSERT_TRUE(w.generator);
  ASSERT_TRUE(w.net_version);
  EXPECT_EQ(to_string(*w.generator), "1.15.0");
  EXPECT_EQ(to_string(*w.net_version), "1.9.0");
  EXPECT_EQ(error_of(test_support::source_dir() + "/scenarios/tests/bridge.net.xml", k1_15), "");
}

TEST(NetVersion, NewerNetIsOneLineNamingBothVersions) {
  test_support::TempDir dir;
  const std::string net = write(dir / "new.net.xml", rewritten("1.20.0", "1.20"));
  const std::string e = error_of(net, k1_15);
  EXPECT_EQ(e, net +
                   ": written by SUMO 1.20.0 (<net version=\"1.20\">); this machine has SUMO "
                   "1.15.0: rebuild the network from its sources (OSM, plain XML) with netconvert "
                   "1.15, or install SUMO 1.20 or newer");
  EXPECT_EQ(e.find('\n'), std::string::npos);
}

TEST(NetVersion, EitherVersionAloneIsEnough) {
  test_support::TempDir dir;
  // No generator comment: the format version speaks for the writer.
  EXPECT_NE(error_of(write(dir / "a.net.xml", rewritten("", "1.20")), k1_15)
                .find("written by SUMO 1.20+ (<net version=\"1.20\">)"),
            std::string::npos);
  // A newer netconvert that kept an older format (1.16 to 1.19 wrote "1.16").
  EXPECT_NE(error_of(write(dir / "b.net.xml", rewritten("1.18.0", "1.16")), k1_15)
                .find("written by SUMO 1.18.0"),
            std::string::npos);
  // Same minor, newer patch; or older: fine.
  EXPECT_EQ(error_of(write(dir / "c.net.xml", rewritten("1.15.2", "1.9")), k1_15), "");
  EXPECT_EQ(error_of(write(dir / "d.net.xml", rewritten("1.12.0", "1.9")), k1_15), "");
}

TEST(NetVersion, GzipNetIsReadToo) {
  test_support::TempDir dir;
  const std::string text = rewritten("1.20.0", "1.20");
  const std::string path = dir / "new.net.xml.gz";
  gzFile gz = gzopen(path.c_str(), "wb");
  ASSERT_NE(gz, nullptr);
  ASSERT_EQ(gzwrite(gz, text.data(), static_cast<unsigned>(text.size())),
            static_cast<int>(text.size()));
  gzclose(gz);
  EXPECT_NE(error_of(path, k1_15).find("written by SUMO 1.20.0"), std::string::npos);
}

TEST(NetVersion, ScenarioAndStaticWorldFailBeforeParsingTheNet) {
  const auto installed = installed_sumo_version();
  if (!installed) GTEST_SKIP() << "configure found no `sumo --version`: nothing to compare with";
  test_support::TempDir dir;
  // A net from a SUMO one minor newer than this machine's, with a vehicle class this
  // SUMO would reject only deep in the file.
  const SumoVersion next{installed->major, installed->minor + 1, 0};
  std::string text =
      rewritten(to_string(next), std::to_string(next.major) + "." + std::to_string(next.minor));
  text = std::regex_replace(text, std::regex("<lane id="), "<lane allow=\"cable_car subway\" id=");
  write(dir / "new.net.xml", text);
  const std::string cfg = write(dir / "new.sumocfg",
                                "<configuration><input><net-file value=\"new.net.xml\"/>"
                                "</input></configuration>\n");
  const std::string want = "written by SUMO " + to_string(next);
  try {
    load_scenario(cfg);
    FAIL() << "load_scenario accepted a newer net";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
    EXPECT_EQ(e.where(), dir / "new.net.xml");
  }
  try {
    static_world_from_sumocfg(cfg);
    FAIL() << "static_world_from_sumocfg accepted a newer net";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
  }
  // The unmodified net loads through the same two paths.
  write(dir / "new.net.xml", bridge_net());
  EXPECT_NO_THROW(load_scenario(cfg));
  EXPECT_FALSE(static_world_from_sumocfg(cfg).net.lanes.empty());
}
