// `coopsim bench show`: a store's bench nights and cells as JSON, for scripts and for
// a look without the sqlite3 tool.
#include <filesystem>

#include "bench_internal.hpp"
#include "coopsim/common/error.hpp"

namespace coopsim::jobs {

using namespace bench;

nlohmann::json bench_store_json(const std::string& store_path) {
  if (!std::filesystem::is_regular_file(store_path)) throw Error(store_path, "no such store");
  Store store(store_path);
  nlohmann::json nights = nlohmann::json::array(), cells = nlohmann::json::array();
  for (const Night& n : store.nights()) {
    nights.push_back({{"id", n.id},
                      {"matrix", n.matrix},
                      {"matrix_hash", n.matrix_hash},
                      {"git_commit", n.git_commit},
                      {"machine_fingerprint", n.machine_fingerprint},
                      {"machine_json", n.machine_json},
                      {"shard", n.shard},
                      {"started_at", n.started_at},
                      {"ended_at", n.ended_at},
                      {"status", n.status}});
    for (const CellRow& c : store.cells(n.id))
      cells.push_back({{"id", c.id},
                       {"night_id", c.night_id},
                       {"cell_key", c.cell_key},
                       {"kind", c.kind},
                       {"config_hash", c.config_hash},
                       {"config_json", c.config_json},
                       {"status", c.status},
                       {"error", c.error},
                       {"metrics", c.metrics},
                       {"out_dir", c.out_dir},
                       {"started_at", c.started_at},
                       {"ended_at", c.ended_at}});
  }
  return {{"nights", nights}, {"cells", cells}};
}

}  // namespace coopsim::jobs
