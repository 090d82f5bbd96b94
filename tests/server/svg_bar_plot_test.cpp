// SVG bar charts and the label layout the report's timing chart needs: category labels
// are <text> elements with the names themselves, and no two labels overlap, whether
// they stay horizontal or are rotated. Named x ticks are thinned, whiskers drawn, long
// legend names fit.
#include <gtest/gtest.h>

#include <cmath>
#include <pugixml.hpp>
#include <regex>

#include "coopsim/common/error.hpp"
#include "coopsim/server/svg_plot.hpp"

namespace coopsim::server {
namespace {

struct Label {
  std::string text;
  double x = 0, y = 0, angle = 0;  // angle from transform="rotate(a x y)"
  bool middle = false;
};

std::vector<Label> labels(const std::string& svg, const char* cls) {
  pugi::xml_document doc;
  const auto ok = doc.load_string(svg.c_str());
  EXPECT_TRUE(ok) << ok.description();
  std::vector<Label> out;
  for (const auto& n : doc.select_nodes((std::string("//text[@class='") + cls + "']").c_str())) {
    Label l;
    l.text = n.node().text().get();
    l.x = n.node().attribute("x").as_double();
    l.y = n.node().attribute("y").as_double();
    l.middle = std::string(n.node().attribute("text-anchor").value()) == "middle";
    std::smatch m;
    const std::string t = n.node().attribute("transform").value();
    if (std::regex_search(t, m, std::regex(R"(rotate\(([-0-9.]+))"))) l.angle = std::stod(m[1]);
    out.push_back(l);
  }
  return out;
}

// Neighbouring labels must not overlap: horizontal ones by their estimated widths,
// rotated ones by their perpendicular distance (parallel lines of text).
void expect_apart(const std::vector<Label>& l) {
  for (std::size_t i = 1; i < l.size(); ++i) {
    const double dx = l[i].x - l[i - 1].x;
    ASSERT_GT(dx, 0) << l[i].text;
    if (l[i].angle == 0) {
      ASSERT_TRUE(l[i].middle);
      const double need = 0.5 * kLabelCharPx * (l[i].text.size() + l[i - 1].text.size());
      EXPECT_GE(dx, need) << l[i - 1].text << " / " << l[i].text;
    } else {
      const double gap = dx * std::sin(std::abs(l[i].angle) * M_PI / 180.0);
      EXPECT_GE(gap, kLabelFontPx) << l[i - 1].text << " / " << l[i].text;
    }
  }
}

SvgBarPlot stages_plot() {
  SvgBarPlot p;
  p.title = "Timing breakdown";
  p.y_label = "ms";
  p.groups = {"bev_ms",    "compress_ms",     "connectivity_ms", "decompress_warp_ms",
              "encode_ms", "fuse_ms",         "gather_ms",       "heads_ms",
              "nms_ms",    "plan_publish_ms", "publish_ms",      "raycast_all_ms"};
  p.series = {"run 1 (core)"};
  p.values = {{0.8, 2.4, 0.09, 10.3, 6.6, 28.2, 0.09, 11.0, 0.05, 0.4, 0.07, 10.5}};
  return p;
}

TEST(SvgBarPlot, LongStageNamesAreRotatedTextThatDoesNotOverlap) {
  const std::string svg = render_svg_bar_plot(stages_plot());
  const auto l = labels(svg, "category");
  ASSERT_EQ(l.size(), 12u);
  for (std::size_t i = 0; i < l.size(); ++i) EXPECT_EQ(l[i].text, stages_plot().groups[i]);
  EXPECT_EQ(l[0].angle, -45);  // 18-character names do not fit a 940 px slot of 12
  expect_apart(l);
  // The rotated labels stay inside the picture (left edge: the longest label's run).
  pugi::xml_document doc;
  doc.load_string(svg.c_str());
  const double h = doc.child("svg").attribute("height").as_double();
  for (const Label& x : l) {
    const double reach = kLabelCharPx * x.text.size() * std::sqrt(0.5);
    EXPECT_GE(x.x - reach, 0) << x.text;
    EXPECT_LE(x.y + reach, h) << x.text;
  }
}

TEST(SvgBarPlot, ManyGroupsWidenThePictureInsteadOfOverlapping) {
  SvgBarPlot p = stages_plot();
  for (int k = 0; k < 4; ++k)
    for (std::size_t i = 0; i < 12; ++i) {
      p.groups.push_back(p.groups[i] + std::to_string(k));
      p.values[0].push_back(1.0);
    }
  const std::string svg = render_svg_bar_plot(p);
  expect_apart(labels(svg, "category"));
  pugi::xml_document doc;
  doc.load_string(svg.c_str());
  EXPECT_GE(doc.child("svg").attribute("width").as_double(), 60 * kMinSlotPx);
}

TEST(SvgBarPlot, ShortLabelsStayHorizontalAndBarsScale) {
  SvgBarPlot p;
  p.title = "Safety";
  p.y_label = "count";
  p.groups = {"core", "late"};
  p.series = {"collisions", "hard brakes"};
  p.values = {{1, 2}, {4, 0}};
  const std::string svg = render_svg_bar_plot(p);
  const auto l = labels(svg, "category");
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[0].angle, 0);
  expect_apart(l);
  pugi::xml_document doc;
  doc.load_string(svg.c_str());
  std::vector<double> heights;
  for (const auto& n : doc.select_nodes("//rect[@class='bar']"))
    heights.push_back(n.node().attribute("height").as_double());
  ASSERT_EQ(heights.size(), 4u);  // group-major: core/collisions, core/hard brakes, ...
  EXPECT_NEAR(heights[1], 4 * heights[0], 0.5);
  EXPECT_NEAR(heights[2], 2 * heights[0], 0.5);
  EXPECT_EQ(heights[3], 0);
  const auto values = labels(svg, "value");
  EXPECT_EQ(values.size(), 4u);  // "1", "4", "2", "0" above their bars
}

TEST(SvgBarPlot, BadInputNamesThePlot) {
  SvgBarPlot p;
  p.title = "empty";
  EXPECT_THROW(render_svg_bar_plot(p), Error);
  p.groups = {"a", "b"};
  p.series = {"s"};
  p.values = {{1.0}};
  try {
    render_svg_bar_plot(p);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bar plot 'empty'"), std::string::npos) << e.what();
  }
  p.values = {{1.0, NAN}};
  EXPECT_THROW(render_svg_bar_plot(p), Error);
}

TEST(SvgPlot, NamedTicksAreThinnedAndWhiskersDrawn) {
  SvgPlot p;
  p.title = "trend";
  p.width_px = 700;
  SvgSeries s;
  s.name = "cell";
  for (int i = 0; i < 40; ++i) {
    p.x_ticks.push_back({double(i), "#" + std::to_string(100 + i) + " 12-" + std::to_string(i)});
    s.x.push_back(i), s.y.push_back(i), s.y_lo.push_back(i - 1), s.y_hi.push_back(i + 2);
  }
  p.series.push_back(s);
  const std::string svg = render_svg_plot(p);
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(svg.c_str()));
  std::vector<double> xs;
  for (const auto& n : doc.select_nodes("//text")) {
    const std::string t = n.node().text().get();
    if (t.rfind("#", 0) == 0) xs.push_back(n.node().attribute("x").as_double());
  }
  ASSERT_GE(xs.size(), 3u);
  ASSERT_LT(xs.size(), 40u);  // 40 labels of ~80 px do not fit 360 px of plot
  for (std::size_t i = 1; i < xs.size(); ++i) EXPECT_GE(xs[i] - xs[i - 1], 9 * 8.4);
  EXPECT_EQ(doc.select_nodes("//line[@class='whisker']").size(), 40u);
  s.y_hi.pop_back();
  p.series = {s};
  EXPECT_THROW(render_svg_plot(p), Error);
}

}  // namespace
}  // namespace coopsim::server

namespace coopsim::server {
namespace {

TEST(SvgPlot, LongLegendNamesWidenThePictureInsteadOfBeingCut) {
  SvgPlot p;
  p.title = "links";
  const std::string name = "links delivered (fraction), /tmp/some/long/run/folder (core)";
  SvgSeries series;
  series.name = name;
  series.x = {0, 1};
  series.y = {0, 1};
  p.series.push_back(series);
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(render_svg_plot(p).c_str()));
  const double width = doc.child("svg").attribute("width").as_double();
  for (const auto& n : doc.select_nodes("//text")) {
    if (n.node().text().get() == name) {
      EXPECT_LE(n.node().attribute("x").as_double() + kLabelCharPx * 13 / 12 * name.size(), width);
    }
  }
  EXPECT_GT(width, 940);
}

}  // namespace
}  // namespace coopsim::server
