#include "report_data.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>

#include "coopsim/common/error.hpp"

namespace coopsim::server {

const BucketMetrics* RunView::bucket(const std::string& dim, const std::string& lab) const {
  for (const auto& b : buckets)
    if (b.key.dimension == dim && b.key.label == lab) return &b;
  return nullptr;
}

std::vector<const BucketMetrics*> RunView::dimension(const std::string& dim) const {
  std::vector<const BucketMetrics*> out;
  for (const auto& b : buckets)
    if (b.key.dimension == dim) out.push_back(&b);
  std::sort(out.begin(), out.end(), [&](const BucketMetrics* a, const BucketMetrics* b) {
    return bucket_x(dim, a->key.label) < bucket_x(dim, b->key.label);
  });
  return out;
}

double RunView::ap(double threshold) const {
  const BucketMetrics* b = bucket("all", "all");
  if (!b) return 0.0;
  return threshold < 0.6 ? b->ap50 : b->ap70;
}

double RunView::kb_per_message() const {
  return totals.value("bytes_per_message_mean", 0.0) / 1000.0;
}

RunView load_run_view(const RunStore& store, std::int64_t run_id, bool with_steps) {
  const auto info = store.run(run_id);
  if (!info) throw Error(store.path(), "no run with id " + std::to_string(run_id));
  RunView v;
  v.info = *info;
  v.totals = nlohmann::json::parse(info->totals_json, nullptr, false);
  if (!v.totals.is_object()) v.totals = nlohmann::json::object();
  v.config = nlohmann::json::parse(info->config_json, nullptr, false);
  if (!v.config.is_object()) v.config = nlohmann::json::object();
  v.buckets = store.buckets(run_id);
  if (with_steps) v.steps = store.metrics(run_id, 0, std::numeric_limits<std::int64_t>::max());
  v.label = "run " + std::to_string(run_id) + " (" + info->method + ")";
  return v;
}

std::string md_num(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string md_row(const std::vector<std::string>& cells) {
  std::string s = "|";
  for (const auto& c : cells) s += " " + c + " |";
  return s + "\n";
}

std::string md_header(const std::vector<std::string>& cells) {
  std::string s = md_row(cells) + "|";
  for (std::size_t i = 0; i < cells.size(); ++i) s += i ? " ---: |" : " --- |";
  return s + "\n";
}

std::string md_keyed_table(const std::string& title, const std::vector<std::string>& labels,
                           const std::vector<std::map<std::string, double>>& per_run,
                           int decimals) {
  std::map<std::string, int> keys;
  for (const auto& m : per_run)
    for (const auto& [k, v] : m) keys.emplace(k, 0);
  std::string md = "\n## " + title + "\n\n";
  if (keys.empty()) return md + "none recorded\n";
  std::vector<std::string> h{""};
  h.insert(h.end(), labels.begin(), labels.end());
  md += md_header(h);
  for (const auto& [k, unused] : keys) {
    std::vector<std::string> c{k};
    for (const auto& m : per_run) {
      const auto it = m.find(k);
      c.push_back(it == m.end() ? "-" : md_num(it->second, decimals));
    }
    md += md_row(c);
  }
  return md;
}

double bucket_x(const std::string& dimension, const std::string& label) {
  if (label == "none") return -1.0;
  if (label.front() == '[') {
    // "[a,b)" or "[a,b]": the midpoint.
    const auto comma = label.find(',');
    const double a = std::stod(label.substr(1, comma - 1));
    const double b = std::stod(label.substr(comma + 1, label.size() - comma - 2));
    return 0.5 * (a + b);
  }
  if (dimension == "outage") {
    if (label == "before") return 0;
    if (label == "during") return 1;
    return 2;
  }
  try {
    return std::stod(label);  // "3", "7+" -> 7, "70+" -> 70
  } catch (const std::exception&) {
    return 0.0;
  }
}

}  // namespace coopsim::server
