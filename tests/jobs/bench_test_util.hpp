#pragma once
// `coopsim bench` under test: the real binary on small matrices written by the test,
// the store read back (bench_store_json: real SQLite), junit.xml checked.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "coopsim/jobs/bench.hpp"
#include "coopsim/test_support/files.hpp"
#include "coopsim/test_support/paths.hpp"
#include "coopsim/test_support/process.hpp"

namespace coopsim::jobs::testing {

// A matrix of `cells` run cells of urban_grid: methods core, late, none (in that order,
// as many as asked), 3 CAVs, `steps` steps (AP is defined from about 25 on), one seed;
// `extra` is appended at the top level (tolerance, timeout_s, components).
inline std::string write_matrix(const std::string& dir, const std::string& name, int cells,
                                int steps, const std::string& extra = "",
                                const std::string& runs_extra = "") {
  static const char* kMethods[] = {"core", "late", "none"};
  std::string methods;
  for (int i = 0; i < cells; ++i) methods += std::string(i ? ", " : "") + kMethods[i];
  const std::string path = dir + "/" + name + ".yaml";
  std::ofstream(path) << "name: " << name << "\nscenario_root: " << test_support::source_dir()
                      << "/scenarios\n"
                      << extra << "runs:\n  scenarios: [urban_grid]\n  methods: [" << methods
                      << "]\n  cavs: [3]\n  seeds: [42]\n  steps: " << steps << "\n  threads: 1\n"
                      << runs_extra;
  return path;
}

inline test_support::CliResult bench(const std::string& args, const std::string& env = "") {
  return test_support::run_coopsim("bench " + args + " --no-progress", env);
}

inline nlohmann::json store_json(const std::string& store) {
  return bench_store_json(store);
}

// The cells of one night, by key.
inline std::map<std::string, nlohmann::json> night_cells(const nlohmann::json& store,
                                                         std::int64_t night) {
  std::map<std::string, nlohmann::json> out;
  for (const auto& c : store["cells"])
    if (c["night_id"].get<std::int64_t>() == night) out[c["cell_key"].get<std::string>()] = c;
  return out;
}

// The quality metrics (compared exactly by the regression check) of a cell.
inline std::map<std::string, double> quality(const nlohmann::json& cell) {
  std::map<std::string, double> q;
  for (const char* k : {"ap50", "ap70", "seg_iou_vehicle", "seg_iou_road", "seg_iou_lane",
                        "bytes_per_message_mean", "collisions", "hard_brakes", "frames_scored",
                        "partners_used_mean", "links_delivered_fraction"})
    if (cell["metrics"].contains(k)) q[k] = cell["metrics"][k].get<double>();
  return q;
}

// junit.xml as CI systems read it: well-formed (balanced tags), a <testsuites> root with
// tests / failures / errors / time, <testsuite>s with the same attributes, whose
// counts match the <testcase>, <failure> and <error> elements; every testcase has a
// classname, a name and a time. Returns the testcases as "classname/name" -> the
// failure or error message ("" when it passed).
inline std::map<std::string, std::string> check_junit(const std::string& path) {
  const std::string xml = test_support::read_bytes(path);
  EXPECT_EQ(xml.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>", 0), 0u) << path;
  // Tag balance.
  std::vector<std::string> stack;
  const std::regex tag(R"(<(/?)([A-Za-z_][A-Za-z0-9_.-]*)([^<>]*?)(/?)>)");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), tag); it != std::sregex_iterator();
       ++it) {
    const auto& m = *it;
    if (m[1] == "/") {
      EXPECT_FALSE(stack.empty()) << "closing " << m[2] << " with nothing open";
      if (stack.empty()) break;
      EXPECT_EQ(stack.back(), m[2].str());
      stack.pop_back();
    } else if (m[4] != "/") {
      stack.push_back(m[2]);
    }
  }
  EXPECT_TRUE(stack.empty()) << "unclosed tags in " << path;
  const auto attr = [](const std::string& element, const std::string& name) {
    std::smatch g;
    const std::regex a("\\b" + name + "=\"([^\"]*)\"");
    return std::regex_search(element, g, a) ? g[1].str() : std::string("<missing>");
  };
  const auto count = [&](const std::string& what) {
    int n = 0;
    for (std::size_t p = xml.find(what); p != std::string::npos; p = xml.find(what, p + 1)) ++n;
    return n;
  };
  std::smatch root;
  EXPECT_TRUE(std::regex_search(xml, root, std::regex("<testsuites[^>]*>"))) << path;
  std::smatch suite;
  EXPECT_TRUE(std::regex_search(xml, suite, std::regex("<testsuite [^>]*>"))) << path;
  for (const std::string& el : {root.str(), suite.str()}) {
    EXPECT_EQ(attr(el, "tests"), std::to_string(count("<testcase "))) << el;
    EXPECT_EQ(attr(el, "failures"), std::to_string(count("<failure "))) << el;
    EXPECT_EQ(attr(el, "errors"), std::to_string(count("<error "))) << el;
    EXPECT_NE(attr(el, "time"), "<missing>") << el;
  }
  std::map<std::string, std::string> cases;
  const std::regex testcase(R"(<testcase ([^>]*?)(/>|>([\s\S]*?)</testcase>))");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), testcase);
       it != std::sregex_iterator(); ++it) {
    const std::string head = (*it)[1], body = (*it)[3];
    EXPECT_NE(attr(head, "classname"), "<missing>");
    EXPECT_NE(attr(head, "name"), "<missing>");
    EXPECT_NE(attr(head, "time"), "<missing>");
    std::string message;
    std::smatch f;
    if (std::regex_search(body, f, std::regex(R"(<(failure|error) message="([^"]*)\")")))
      message = f[1].str() + ": " + f[2].str();
    cases[attr(head, "classname") + "/" + attr(head, "name")] = message;
  }
  EXPECT_EQ(static_cast<int>(cases.size()), count("<testcase "));
  // The JUnit schema itself, where xmllint is installed (Debian's libxml2-utils).
  if (std::system("command -v xmllint >/dev/null 2>&1") == 0) {
    const std::string xsd = test_support::source_dir() + "/tests/jobs/bench_junit.xsd";
    const auto r =
        std::system(("xmllint --noout --schema " + xsd + " " + path + " 2>/dev/null").c_str());
    EXPECT_EQ(r, 0) << "xmllint --schema " << xsd << " " << path;
  } else {
    std::printf("[ note ] xmllint not installed: junit.xml checked without the XSD\n");
  }
  return cases;
}

}  // namespace coopsim::jobs::testing
