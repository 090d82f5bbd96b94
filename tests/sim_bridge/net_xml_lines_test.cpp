// Error locations in big generated files: a fault deep in a city-sized net or polygon
// file still names the right line (and the same message as in a small one), and the
// load stays linear (the old eager "file:line" per element made it quadratic).
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "coopsim/common/error.hpp"
#include "coopsim/sim_bridge/net_model.hpp"
#include "coopsim/sim_bridge/poly_model.hpp"

using namespace coopsim;
using namespace coopsim::sim_bridge;

namespace {

constexpr int kEdges = 60000;  // 180,003 lines, ~7 MB

// A net of kEdges one-lane edges, three lines each after "<net>" on line 1: edge i's
// lane is on line 3 + 3 i. Lane `bad` gets `bad_attrs` instead of its good attributes.
std::string big_net(int bad, const std::string& bad_attrs) {
  std::string s = "<net version=\"1.9\">\n";
  for (int i = 0; i < kEdges; ++i) {
    const std::string id = "e" + std::to_string(i);
    const std::string y = std::to_string(i * 5);
    s += "  <edge id=\"" + id + "\">\n    <lane id=\"" + id + "_0\" ";
    s += i == bad ? bad_attrs : "index=\"0\" speed=\"13.89\" width=\"3.2\"";
    s += " shape=\"0," + y + " 100," + y + "\"/>\n  </edge>\n";
  }
  return s + "</net>\n";
}

int lane_line(int edge) {
  return 3 + 3 * edge;
}

std::string net_error(const std::string& text) {
  try {
    parse_net(text, "big.net.xml");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(NetXmlLines, BigNetLoadsInLinearTime) {
  const std::string text = big_net(-1, "");
  const auto t0 = std::chrono::steady_clock::now();
  const RoadNet net = parse_net(text, "big.net.xml");
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(net.lanes.size(), static_cast<size_t>(kEdges));
  // ~0.2 s here in release; a per-element count of newlines from the start of the file
  // took minutes. Generous for sanitizer builds on a busy machine.
  EXPECT_LT(s, 30.0);
}

TEST(NetXmlLines, BadNumberDeepInABigNetNamesItsLine) {
  const int bad = kEdges - 7;
  const std::string e = net_error(big_net(bad, "index=\"0\" width=\"wide\""));
  EXPECT_EQ(e, "big.net.xml:" + std::to_string(lane_line(bad)) + " <lane id='e" +
                   std::to_string(bad) + "_0'> attribute 'width': not a finite number: 'wide'");
}

TEST(NetXmlLines, BadShapeAndMissingAttributeNameTheirLines) {
  const int bad = 41234;
  const std::string w = "big.net.xml:" + std::to_string(lane_line(bad)) + " <lane id='e41234_0'>";
  // The bad shape replaces the good one: the attribute comes twice, pugixml keeps the first.
  EXPECT_EQ(net_error(big_net(bad, "index=\"0\" shape=\"0,0 1,y\"")),
            w + " shape: not a finite number: 'y'");
  EXPECT_EQ(net_error(big_net(bad, "index=\"0\" shape=\"0,0 7\"")),
            w + ": shape point '7' is not x,y");
  EXPECT_EQ(net_error(big_net(bad, "speed=\"1\"")), w + ": missing attribute 'index'");
  EXPECT_EQ(net_error(big_net(bad, "index=\"0\" width=\"-2\"")), w + ": lane width must be > 0");
}

TEST(NetXmlLines, FirstAndLastLines) {
  EXPECT_EQ(net_error("<routes/>"),
            "big.net.xml:1 <routes>: expected a SUMO network with root <net>");
  // Last line without a newline; the attribute value spans lines 2-3.
  EXPECT_EQ(
      net_error("<net>\n<location netOffset=\"0,0\"\nconvBoundary=\"1,2\"/>\n"
                "<edge id=\"a\"><lane id=\"a_0\" index=\"x\" shape=\"0,0 1,0\"/></edge></net>"),
      "big.net.xml:2 <location>: convBoundary needs 4 numbers");
  EXPECT_EQ(net_error("<net>\n\n<location netOffset=\"0,q\"/></net>"),
            "big.net.xml:3 <location> netOffset shape: not a finite number: 'q'");
  EXPECT_EQ(net_error("<net>\n<edge id=\"a\"><lane id=\"a_0\" index=\"x\" shape=\"0,0 1,0\"/>"
                      "</edge></net>"),
            "big.net.xml:2 <lane id='a_0'> attribute 'index': not a finite number: 'x'");
}

TEST(NetXmlLines, WarningDeepInABigPolygonFileNamesItsLine) {
  // 30,000 buildings, one per line after "<additional>" on line 1; one is a bow tie.
  constexpr int kPolys = 30000, kBad = 29876;
  std::string s = "<additional>\n";
  for (int i = 0; i < kPolys; ++i) {
    const std::string shape = i == kBad ? "0,0 10,10 10,0 0,10" : "0,0 10,0 10,10 0,10";
    s += "  <poly id=\"b" + std::to_string(i) + "\" type=\"building\" shape=\"" + shape + "\"/>\n";
  }
  const PolyData d = parse_polygons(s + "</additional>\n", "big.poly.xml");
  EXPECT_EQ(d.buildings.size(), static_cast<size_t>(kPolys - 1));
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_EQ(d.warnings[0], "big.poly.xml:" + std::to_string(2 + kBad) + " <poly id='b" +
                               std::to_string(kBad) +
                               "'>: building outline intersects itself, skipped");
}
