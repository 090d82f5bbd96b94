// `coopsim bench merge OUT IN...`: the shards of a night, each run on its own node with
// its own store, joined into one store. Nights of the same matrix (name and hash),
// commit and shard count become one night whose shard text lists the shards it holds
// ("1,2,3/3"); it is done when every shard is there, every shard night was done and
// every cell is done. An unsharded night is copied as it is. Cells keep their rows
// (a done cell is never replaced by a failed copy of itself). The runs table is not
// touched: bench cells reference no run rows.
#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "bench_internal.hpp"
#include "coopsim/common/error.hpp"

namespace fs = std::filesystem;

namespace coopsim::jobs {

using namespace bench;

namespace {

// "2/3" or "1,3/3" -> {1, 2}-style set and the count; count 0 for "".
std::set<int> shard_set(const std::string& text, int& count) {
  std::set<int> s;
  count = 0;
  const auto slash = text.find('/');
  if (slash == std::string::npos) return s;
  count = std::stoi(text.substr(slash + 1));
  std::stringstream in(text.substr(0, slash));
  for (std::string item; std::getline(in, item, ',');) s.insert(std::stoi(item));
  return s;
}

// True when every incoming cell is in `have` with the same start (the same shard night).
bool same_cells(const std::vector<CellRow>& have, const std::vector<CellRow>& incoming) {
  std::map<std::string, std::string> started;
  for (const CellRow& c : have) started[c.cell_key] = c.started_at;
  for (const CellRow& c : incoming) {
    const auto it = started.find(c.cell_key);
    if (it == started.end() || it->second != c.started_at) return false;
  }
  return true;
}

std::string shard_text(const std::set<int>& s, int count) {
  std::string t;
  for (int i : s) t += (t.empty() ? "" : ",") + std::to_string(i);
  return t + "/" + std::to_string(count);
}

}  // namespace

BenchMergeResult merge_bench_stores(const std::string& out_store,
                                    const std::vector<std::string>& in_stores) {
  if (in_stores.empty()) throw UsageError("bench merge", "no input store");
  for (const std::string& in : in_stores) {
    if (!fs::is_regular_file(in)) throw Error(in, "bench merge: no such store");
    std::error_code ec;
    if (fs::exists(out_store) && fs::equivalent(in, out_store, ec))
      throw UsageError("bench merge", "the output store " + out_store + " is also an input");
  }
  Store out(out_store);
  BenchMergeResult result;
  std::map<std::int64_t, bool> all_inputs_done;  // merged night -> every input night done
  for (const std::string& in_path : in_stores) {
    Store in(in_path);
    for (const Night& n : in.nights()) {
      int count = 0;
      const std::set<int> shards = shard_set(n.shard, count);
      std::int64_t target = 0;
      const std::vector<CellRow> incoming = in.cells(n.id);
      if (count > 0) {
        // The newest night of this matrix, commit and shard count that lacks these
        // shards, or holds exactly these cells already (merging a store again); a
        // second night of one commit (a rerun) so becomes a night of its own.
        const std::vector<Night> have = out.nights();
        for (auto o = have.rbegin(); o != have.rend(); ++o) {
          int c = 0;
          const std::set<int> held = shard_set(o->shard, c);
          if (c != count || o->matrix != n.matrix || o->matrix_hash != n.matrix_hash ||
              o->git_commit != n.git_commit)
            continue;
          bool overlap = false;
          for (int i : shards) overlap = overlap || held.count(i);
          if (overlap && !same_cells(out.cells(o->id), incoming)) continue;
          target = o->id;
          break;
        }
      }
      if (target == 0) {
        Night copy = n;
        target = out.add_night(copy);
        all_inputs_done[target] = n.status == "done";
      } else {
        Night t = *out.night(target);
        int c = 0;
        std::set<int> merged = shard_set(t.shard, c);
        merged.insert(shards.begin(), shards.end());
        out.set_night_shard(target, shard_text(merged, count));
        if (t.machine_fingerprint != n.machine_fingerprint &&
            t.machine_fingerprint.rfind("mixed", 0) != 0) {
          // Timings of different kinds of machine are never compared: a mixed night is a
          // baseline only for another mixed night.
          out.set_night_fingerprint(target, "mixed");
        }
        out.end_night(target, t.status, std::max(t.ended_at, n.ended_at));
        if (!all_inputs_done.count(target)) all_inputs_done[target] = t.status == "done";
        all_inputs_done[target] = all_inputs_done[target] && n.status == "done";
      }
      std::map<std::string, CellRow> have;
      for (CellRow& c : out.cells(target)) have[c.cell_key] = c;
      for (CellRow c : incoming) {
        const auto it = have.find(c.cell_key);
        if (it != have.end() && it->second.status == "done" && c.status != "done") continue;
        c.night_id = target;
        out.put_cell(c);
        ++result.cells_copied;
      }
      if (std::find(result.nights.begin(), result.nights.end(), target) == result.nights.end())
        result.nights.push_back(target);
    }
  }
  for (const std::int64_t id : result.nights) {
    const Night t = *out.night(id);
    int count = 0;
    const std::set<int> shards = shard_set(t.shard, count);
    if (count == 0) continue;  // an unsharded night keeps its status
    bool cells_done = true;
    for (const CellRow& c : out.cells(id)) cells_done = cells_done && c.status == "done";
    const bool complete = static_cast<int>(shards.size()) == count;
    out.end_night(id, complete && cells_done && all_inputs_done[id] ? "done" : "partial",
                  t.ended_at);
  }
  return result;
}

}  // namespace coopsim::jobs
