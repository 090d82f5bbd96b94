#include "bench_page.hpp"

#include <cctype>
#include <cstdio>
#include <sstream>

#include "coopsim/server/machine_json.hpp"
#include "coopsim/server/svg_plot.hpp"

namespace coopsim::server {

namespace {

const char* kHead = R"html(<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>coopsim benchmark nights</title>
<style>
body{font:14px/1.4 system-ui,sans-serif;margin:0;background:#14161a;color:#dde}
header{padding:10px 18px;background:#1e2128;display:flex;gap:24px;align-items:baseline}
h1{font-size:18px;margin:0} h2{font-size:16px} .muted{color:#889} a{color:#9bf}
main{padding:14px} table{border-collapse:collapse;font-size:13px;margin-bottom:14px}
td,th{padding:3px 8px;text-align:left;border-bottom:1px solid #333} th{color:#99a}
figure.trend{display:inline-block;margin:0 14px 14px 0;background:#fff;border-radius:4px}
figure.trend svg{display:block;max-width:100%;height:auto}
</style></head><body>
<header><h1>coopsim benchmark nights</h1><a href="/">runs dashboard</a></header><main>
)html";

std::string esc(const std::string& s) {
  return xml_escape(s);
}

// Query-string value: everything but unreserved characters percent-encoded.
std::string url(const std::string& s) {
  std::string out;
  for (const unsigned char c : s) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~') {
      out += static_cast<char>(c);
    } else {
      char b[4];
      std::snprintf(b, sizeof b, "%%%02X", c);
      out += b;
    }
  }
  return out;
}

void matrices(std::ostringstream& o, const BenchHistory& h) {
  o << "<h2>Matrices</h2>\n<table id=\"matrices\"><tr><th>matrix</th><th>nights</th>"
       "<th>machines (newest first)</th><th>last night started</th></tr>\n";
  for (const BenchMatrixInfo& m : h.matrices()) {
    o << "<tr><td><a href=\"/bench?matrix=" << url(m.matrix) << "\">" << esc(m.matrix)
      << "</a></td><td>" << m.nights << "</td><td>";
    for (const std::string& fp : m.machine_fingerprints)
      o << "<a href=\"/bench?matrix=" << url(m.matrix) << "&amp;machine=" << url(fp) << "\">"
        << esc(fp) << "</a> ";
    o << "</td><td>" << esc(m.last_started_at) << "</td></tr>\n";
  }
  o << "</table>\n";
}

void trend(std::ostringstream& o, const BenchHistory& h, const std::string& matrix,
           const std::string& machine) {
  const BenchTrend t = h.trend(matrix, machine);
  o << "<h2>Matrix " << esc(matrix) << "</h2>\n";
  if (t.nights.empty()) {
    o << "<p id=\"no-nights\">No benchmark night of matrix " << esc(matrix)
      << (machine.empty() ? "" : " on machine " + esc(machine)) << ".</p>\n";
    return;
  }
  o << "<p class=\"muted\">machine " << esc(t.machine_fingerprint) << ": "
    << esc(machine_summary(t.nights.back().machine_json)) << "</p>\n"
    << "<table id=\"nights\"><tr><th>night</th><th>started</th><th>ended</th><th>status</th>"
       "<th>commit</th><th>shard</th><th>cells done</th><th>failed</th></tr>\n";
  for (const BenchNightInfo& n : t.nights)
    o << "<tr><td>#" << n.id << "</td><td>" << esc(n.started_at) << "</td><td>" << esc(n.ended_at)
      << "</td><td>" << esc(n.status) << "</td><td>" << esc(n.git_commit.substr(0, 12))
      << "</td><td>" << esc(n.shard) << "</td><td>" << n.cells_done << "</td><td>" << n.cells_failed
      << "</td></tr>\n";
  o << "</table>\n";
  const auto metrics = t.metrics();
  if (metrics.empty()) o << "<p id=\"no-metrics\">No finished cell has metrics yet.</p>\n";
  for (const std::string& m : metrics)
    o << "<figure class=\"trend\" data-metric=\"" << esc(m) << "\">\n"
      << render_bench_trend_svg(t, m) << "</figure>\n";
}

}  // namespace

std::string bench_page_html(const BenchHistory& h, const std::string& matrix,
                            const std::string& machine) {
  std::ostringstream o;
  o << kHead;
  if (!h.has_tables()) {
    o << "<p id=\"no-bench\">There are no benchmark nights in this store yet: "
         "<code>coopsim bench</code> records them.</p>\n";
  } else {
    matrices(o, h);
    if (!matrix.empty()) trend(o, h, matrix, machine);
  }
  o << "</main></body></html>\n";
  return o.str();
}

}  // namespace coopsim::server
