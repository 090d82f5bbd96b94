// junit.xml as CI systems read it (the Jenkins / GitLab / GitHub JUnit conventions):
// <testsuites tests failures errors time> with one <testsuite> per night and one
// <testcase classname="cell key" name="metric"> per cell x check; a regression is a
// <failure message type="regression">, a failed cell an <error message type="failed">,
// a check without a baseline a <skipped message>.
#include <map>

#include "bench_internal.hpp"
#include "coopsim/common/atomic_file.hpp"

namespace coopsim::jobs::bench {

namespace {

std::string xml(const std::string& s) {
  std::string o;
  for (const unsigned char ch : s) {
    switch (ch) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      case '\'':
        o += "&apos;";
        break;
      default:
        if (ch < 0x20 && ch != '\t' && ch != '\n')
          o += ' ';  // not allowed in XML 1.0
        else
          o += static_cast<char>(ch);
    }
  }
  return o;
}

double cell_seconds(const CellRow& c) {
  // started_at / ended_at are whole-second UTC stamps: the time of the cell, not the check.
  auto parse = [](const std::string& t) {
    std::tm tm{};
    if (t.size() < 19 || !strptime(t.c_str(), "%Y-%m-%dT%H:%M:%S", &tm)) return -1.0;
    return static_cast<double>(timegm(&tm));
  };
  const double a = parse(c.started_at), b = parse(c.ended_at);
  return a >= 0 && b >= a ? b - a : 0.0;
}

}  // namespace

void write_junit_xml(const ReportInput& in, const std::string& path) {
  std::map<std::string, const CellRow*> cells;
  for (const CellRow& c : in.cells) cells[c.cell_key] = &c;
  int failures = 0, errors = 0, skipped = 0;
  double time_s = 0;
  std::string cases;
  for (const Check& k : in.checks) {
    const CellRow* cell = cells.count(k.cell_key) ? cells[k.cell_key] : nullptr;
    const double t = k.metric == "completed" && cell ? cell_seconds(*cell) : 0.0;
    time_s += t;
    cases += "    <testcase classname=\"" + xml("bench." + in.night.matrix + "." + k.cell_key) +
             "\" name=\"" + xml(k.metric) + "\" time=\"" + std::to_string(t) + "\"";
    if (k.verdict == "regression") {
      ++failures;
      cases += ">\n      <failure message=\"" + xml(k.message) + "\" type=\"regression\">" +
               xml(k.rule) + "</failure>\n    </testcase>\n";
    } else if (k.verdict == "failed") {
      ++errors;
      cases += ">\n      <error message=\"" + xml(k.message) + "\" type=\"failed\">" +
               xml(cell ? "output: " + cell->out_dir : "") + "</error>\n    </testcase>\n";
    } else if (k.verdict == "new") {
      ++skipped;
      cases += ">\n      <skipped message=\"" + xml(k.message) + "\"/>\n    </testcase>\n";
    } else {
      cases += "/>\n";
    }
  }
  const std::string n = std::to_string(in.checks.size()), f = std::to_string(failures),
                    e = std::to_string(errors), s = std::to_string(skipped),
                    ts = std::to_string(time_s);
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<testsuites name=\"coopsim bench\" tests=\"" + n + "\" failures=\"" + f + "\" errors=\"" +
         e + "\" skipped=\"" + s + "\" time=\"" + ts + "\">\n";
  out += "  <testsuite name=\"" + xml("bench." + in.night.matrix) + "\" tests=\"" + n +
         "\" failures=\"" + f + "\" errors=\"" + e + "\" skipped=\"" + s + "\" time=\"" + ts +
         "\" timestamp=\"" + xml(in.night.started_at) + "\" hostname=\"" +
         xml(in.night.machine_fingerprint) + "\">\n";
  out += "    <properties>\n      <property name=\"night\" value=\"" + std::to_string(in.night.id) +
         "\"/>\n      <property name=\"git_commit\" value=\"" + xml(in.night.git_commit) +
         "\"/>\n      <property name=\"baseline\" value=\"" +
         (in.baseline ? std::to_string(in.baseline->id) : std::string("none")) +
         "\"/>\n      <property name=\"test_injection\" value=\"" + xml(in.injection) +
         "\"/>\n    </properties>\n";
  out += cases + "  </testsuite>\n</testsuites>\n";
  write_file_atomic(path, out);
}

}  // namespace coopsim::jobs::bench
