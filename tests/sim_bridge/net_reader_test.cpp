// .net.xml parsing against the hand-written tests/data/tiny.net.xml (known values).
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "coopsim/common/error.hpp"
#include "coopsim/sim_bridge/net_model.hpp"

using namespace coopsim;
using namespace coopsim::sim_bridge;

namespace {

const std::string kData = std::string(COOPSIM_SOURCE_DIR) + "/tests/data/";

const NetLane& lane(const RoadNet& n, const std::string& id) {
  for (const auto& l : n.lanes) {
    if (l.id == id) return l;
  }
  throw std::runtime_error("no lane " + id);
}

void check_tiny(const RoadNet& n) {
  ASSERT_EQ(n.lanes.size(), 5u);
  EXPECT_EQ(n.internal_lane_count(), 1);
  EXPECT_EQ(n.normal_edge_count(), 3);
  EXPECT_EQ(n.edges.size(), 4u);
  EXPECT_EQ(n.junctions.size(), 4u);
  EXPECT_EQ(n.connections, 2);
  EXPECT_TRUE(n.location.present);
  EXPECT_DOUBLE_EQ(n.location.net_offset.x, -500.0);
  EXPECT_DOUBLE_EQ(n.location.net_offset.y, -200.0);
  EXPECT_DOUBLE_EQ(n.location.conv_boundary[1], -6.4);
  EXPECT_DOUBLE_EQ(n.location.conv_boundary[2], 104.0);
  const NetLane& e00 = lane(n, "E0_0");
  EXPECT_EQ(e00.edge_id, "E0");
  EXPECT_EQ(e00.index, 0);
  EXPECT_DOUBLE_EQ(e00.width_m, 3.2);  // absent attribute: SUMO's default
  ASSERT_EQ(e00.shape.size(), 2u);
  EXPECT_DOUBLE_EQ(e00.shape[1].x, 100.0);
  EXPECT_DOUBLE_EQ(e00.shape[1].y, -4.8);
  EXPECT_FALSE(e00.internal);
  const NetLane& in = lane(n, ":J1_0_0");
  EXPECT_TRUE(in.internal);
  EXPECT_EQ(in.shape.size(), 4u);
  EXPECT_TRUE(lane(n, "-E0_0").allows("passenger"));
  EXPECT_FALSE(lane(n, "-E0_0").allows("bicycle"));    // allow list without bicycle
  EXPECT_FALSE(lane(n, "E0_1").allows("pedestrian"));  // disallowed
  EXPECT_TRUE(lane(n, "E0_1").allows("truck"));
  EXPECT_FALSE(lane(n, "P_0").drivable());
  // Edges list their lanes ordered by index.
  for (const auto& e : n.edges) {
    if (e.id == "E0") {
      ASSERT_EQ(e.lanes.size(), 2u);
      EXPECT_EQ(n.lanes[e.lanes[0]].id, "E0_0");
      EXPECT_EQ(n.lanes[e.lanes[1]].id, "E0_1");
      EXPECT_EQ(e.from, "J0");
      EXPECT_EQ(e.to, "J1");
    }
  }
  for (const auto& j : n.junctions) {
    if (j.id == "J1") {
      EXPECT_EQ(j.type, "priority");
      EXPECT_EQ(j.shape.size(), 4u);
      EXPECT_DOUBLE_EQ(j.pos.x, 100.0);
    }
  }
}

std::string error_of(const std::string& xml) {
  try {
    parse_net(xml, "bad.net.xml");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(NetReader, TinyNetKnownValues) {
  check_tiny(read_net(kData + "tiny.net.xml"));
}

TEST(NetReader, GzipNetGivesTheSameNet) {
  check_tiny(read_net(kData + "tiny.net.xml.gz"));
}

TEST(NetReader, MissingFileNamesThePath) {
  try {
    read_net(kData + "nope.net.xml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("nope.net.xml"), std::string::npos);
  }
}

TEST(NetReader, MalformedXmlNamesFileAndLine) {
  const std::string e = error_of("<net>\n<edge id=\"a\">\n<lane id=\"a_0\"\n</net>\n");
  EXPECT_NE(e.find("bad.net.xml:"), std::string::npos) << e;
  EXPECT_NE(e.find("malformed XML"), std::string::npos) << e;
}

TEST(NetReader, NetWithoutLanesIsAnError) {
  const std::string e =
      error_of("<net>\n<junction id=\"j\" type=\"dead_end\" x=\"0\" y=\"0\"/>\n</net>\n");
  EXPECT_NE(e.find("no lanes"), std::string::npos) << e;
}

TEST(NetReader, WrongRootIsAnError) {
  EXPECT_NE(error_of("<routes/>").find("root <net>"), std::string::npos);
}

TEST(NetReader, UnknownJunctionReferenceNamesTheLine) {
  const std::string e = error_of(
      "<net>\n<edge id=\"a\" from=\"x\" to=\"y\">\n"
      "<lane id=\"a_0\" index=\"0\" shape=\"0,0 1,0\"/>\n</edge>\n</net>\n");
  EXPECT_NE(e.find("bad.net.xml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown junction 'x'"), std::string::npos) << e;
}

TEST(NetReader, UnknownConnectionEdgeIsAnError) {
  const std::string e = error_of(
      "<net>\n<edge id=\"a\">\n<lane id=\"a_0\" index=\"0\" shape=\"0,0 1,0\"/>\n</edge>\n"
      "<connection from=\"a\" to=\"zz\" fromLane=\"0\" toLane=\"0\"/>\n</net>\n");
  EXPECT_NE(e.find("bad.net.xml:5"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown edge 'zz'"), std::string::npos) << e;
}

TEST(NetReader, BadShapeAndNumbersAreErrors) {
  EXPECT_NE(
      error_of("<net><edge id=\"a\"><lane id=\"a_0\" index=\"0\" shape=\"0,0\"/></edge></net>")
          .find("at least 2 points"),
      std::string::npos);
  EXPECT_NE(
      error_of("<net><edge id=\"a\"><lane id=\"a_0\" index=\"0\" shape=\"0,0 1,x\"/></edge></net>")
          .find("not a finite number"),
      std::string::npos);
  EXPECT_NE(
      error_of("<net><edge id=\"a\"><lane id=\"a_0\" index=\"0\" width=\"-1\" shape=\"0,0 1,0\"/>"
               "</edge></net>")
          .find("width must be > 0"),
      std::string::npos);
  EXPECT_NE(error_of("<net><edge id=\"a\"><lane id=\"a_0\" shape=\"0,0 1,0\"/></edge></net>")
                .find("missing attribute 'index'"),
            std::string::npos);
}

// Found by the net_xml fuzzer (tests/fuzz/corpus/net_xml/crash_lane_index_out_of_int.net.xml):
// an index no int holds was cast anyway (undefined behaviour, UBSan's report).
TEST(NetReader, LaneIndexMustBeAWholeNumberInRange) {
  const auto lane = [](const std::string& index) {
    return error_of("<net><edge id=\"a\"><lane id=\"a_0\" index=\"" + index +
                    "\" shape=\"0,0 1,0\"/></edge></net>");
  };
  EXPECT_EQ(lane("3e105"),
            "bad.net.xml:1 <lane id='a_0'> attribute 'index': lane index must be a whole number "
            "in [0, 65536], got 3e105");
  EXPECT_NE(lane("-1").find("lane index must be a whole number"), std::string::npos);
  EXPECT_NE(lane("0.5").find("lane index must be a whole number"), std::string::npos);
  EXPECT_EQ(lane("1"), "");
}

TEST(NetReader, TruncatedGzipIsAnErrorNotACrash) {
  std::ifstream in(kData + "tiny.net.xml.gz", std::ios::binary);
  const std::string gz((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string path = std::string(COOPSIM_BINARY_DIR) + "/truncated.net.xml.gz";
  std::ofstream(path, std::ios::binary) << gz.substr(0, gz.size() / 2);
  try {
    read_net(path);
    FAIL() << "truncated gzip accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("truncated.net.xml.gz"), std::string::npos) << e.what();
  }
}
