// SVG plots (server/svg_plot.hpp) and issue 17's every-method AP-vs-KB figure: the
// documents parse as XML (pugixml), text is escaped, a log axis gets its decades, and
// bad input is an error naming the plot or the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <pugixml.hpp>

#include "coopsim/common/atomic_file.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/server/eval_sweep_plot.hpp"
#include "coopsim/server/svg_plot.hpp"
#include "coopsim/test_support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace coopsim;
using namespace coopsim::server;

namespace {

// Every <text> of the document, in order.
std::vector<std::string> texts(const std::string& svg) {
  pugi::xml_document doc;
  const pugi::xml_parse_result ok = doc.load_string(svg.c_str());
  EXPECT_TRUE(ok) << ok.description();
  std::vector<std::string> out;
  for (const pugi::xpath_node& n : doc.select_nodes("//text")) out.push_back(n.node().text().get());
  return out;
}

bool has(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

fs::path tmp(const std::string& name) {
  return coopsim::test_support::fresh_dir("svg_plot", name);
}

// A series by its first fields; the others keep their defaults (a brace list would
// leave the later vectors to -Wmissing-field-initializers).
SvgSeries series(std::string name, std::vector<double> x, std::vector<double> y, bool connect,
                 std::vector<std::string> point_labels) {
  SvgSeries s;
  s.name = std::move(name);
  s.x = std::move(x);
  s.y = std::move(y);
  s.connect = connect;
  s.point_labels = std::move(point_labels);
  return s;
}

}  // namespace

TEST(SvgPlot, LogAxisDecadesEscapedTextAndParsableXml) {
  SvgPlot p;
  p.title = "AP & bytes <test>";
  p.x_label = "KB";
  p.y_label = "AP@0.7";
  p.log_x = true;
  p.series.push_back(
      series("core <script>", {7.0, 28.0, 66.0}, {0.40, 0.45, 0.47}, true, {"a", "b", "c"}));
  p.series.push_back(series("early", {1352.7}, {0.60}, false, {}));
  p.hlines.push_back({"none (sends nothing)", 0.41});
  const std::vector<std::string> t = texts(render_svg_plot(p));
  EXPECT_TRUE(has(t, "AP & bytes <test>"));  // escaped in the file, the text itself parsed back
  EXPECT_TRUE(has(t, "core <script>"));
  EXPECT_TRUE(has(t, "none (sends nothing)"));
  for (const char* decade : {"1", "10", "100", "1000", "10000"})
    EXPECT_TRUE(has(t, decade)) << decade;
  EXPECT_NE(render_svg_plot(p).find("&lt;script&gt;"), std::string::npos);
  EXPECT_EQ(render_svg_plot(p).find("<script>"), std::string::npos);
}

TEST(SvgPlot, BadInputNamesThePlot) {
  SvgPlot p;
  p.title = "bad";
  p.log_x = true;
  EXPECT_THROW(render_svg_plot(p), Error);  // nothing to draw
  p.series.push_back(series("zero", {0.0}, {0.5}, false, {}));
  try {
    render_svg_plot(p);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("plot 'bad'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("logarithmic"), std::string::npos) << e.what();
  }
  p.series = {series("short", {1.0, 2.0}, {0.5}, true, {})};
  EXPECT_THROW(render_svg_plot(p), Error);
}

TEST(SvgPlot, EveryMethodAsAPointCoreAndWhere2commAsCurves) {
  const fs::path d = tmp("methods");
  write_file_atomic((d / "eval.json").string(), R"({
    "none": {"method": "none", "kb_per_message": 0.0, "ap70": 0.41},
    "late": {"method": "late", "kb_per_message": 0.3, "ap70": 0.62},
    "core": {"method": "core", "kb_per_message": 28.0, "ap70": 0.45},
    "where2comm": {"method": "where2comm", "kb_per_message": 3.4, "ap70": 0.44},
    "core@osm_town": {"method": "core", "kb_per_message": 49.4, "ap70": 0.61}})");
  write_file_atomic((d / "ratio.json").string(), R"({
    "core_ratio_1.0": {"method": "core", "kb_per_message": 34.1, "ap70": 0.47,
                       "settings": {"ratio": 1.0, "wire_values": "int8"}},
    "core_fp16_ratio_1.0": {"method": "core", "kb_per_message": 66.0, "ap70": 0.47,
                            "settings": {"ratio": 1.0, "wire_values": "fp16"}},
    "core_ratio_0.3": {"method": "core", "kb_per_message": 11.8, "ap70": 0.42,
                       "settings": {"ratio": 0.3, "wire_values": "int8"}}})");
  write_file_atomic((d / "w2c.json").string(), R"({
    "where2comm_threshold_0.01": {"method": "where2comm", "kb_per_message": 3.4, "ap70": 0.44,
                                  "settings": {"ratio": 0.81, "confidence_threshold": 0.01}},
    "where2comm_threshold_0.1": {"method": "where2comm", "kb_per_message": 1.2, "ap70": 0.40,
                                 "settings": {"ratio": 0.81, "confidence_threshold": 0.1}}})");
  const std::string path = write_methods_bytes_plot(
      (d / "eval.json").string(), {(d / "ratio.json").string(), (d / "w2c.json").string()},
      (d / "out").string());
  EXPECT_EQ(fs::path(path).filename(), "ap70_vs_kb_methods.svg");
  const std::vector<std::string> t = texts(read_text_file(path));
  for (const char* s :
       {"core (ratio sweep)", "where2comm (threshold sweep)", "late", "core", "where2comm", "r=0.3",
        "r=1", "t=0.01", "t=0.1", "none (sends nothing): 0.410"})
    EXPECT_TRUE(has(t, s)) << s;
  EXPECT_FALSE(has(t, "r=1 fp16"));
  // The unseen map's rows are their own figure.
  const std::vector<std::string> osm = texts(read_text_file(
      write_methods_bytes_plot((d / "eval.json").string(), {}, (d / "osm").string(), "@osm_town")));
  EXPECT_TRUE(has(osm, "core"));
  EXPECT_FALSE(has(osm, "late"));

  write_file_atomic((d / "bad.json").string(), R"({"core": {"ap70": 0.4}})");
  try {
    write_methods_bytes_plot((d / "bad.json").string(), {}, (d / "out").string());
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("lacks kb_per_message"), std::string::npos) << e.what();
  }
}
