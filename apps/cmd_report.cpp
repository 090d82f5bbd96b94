// `coopsim report <run-dir | run id> [--db FILE] [--out DIR] [--compare ID|DIR]`:
// report.md and SVG plots of a run (see coopsim/server/report.hpp).
//   run id   a run in --db (default coopsim_runs.db); output in --out (default report_<id>)
//   run-dir  a folder holding coopsim_runs.db (or --db given): its newest run, or the id
//            written in <dir>/run_id; else a plain `coopsim run` output folder
//            (summary.json + .jsonl logs), compared with another such folder by
//            --compare DIR; output in the folder unless --out is given
#include <filesystem>
#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/server/report.hpp"
#include "coopsim/server/run_store.hpp"

namespace coopsim::cli {

namespace {

struct ReportArgs {
  std::string target, db, out, compare;
};

bool is_id(const std::string& s) {
  return !s.empty() && s.size() < 19 && s.find_first_not_of("0123456789") == std::string::npos;
}

void print_files(const server::ReportFiles& files) {
  std::cout << files.markdown << "\n";
  for (const auto& p : files.plots) std::cout << p << "\n";
  for (const auto& n : files.not_drawn) std::cout << "not drawn: " << n << "\n";
}

void run_report(const ReportArgs& a) {
  namespace fs = std::filesystem;
  server::ReportOptions o;
  std::string dir_run_id;
  if (is_id(a.target)) {
    o.db_path = a.db.empty() ? "coopsim_runs.db" : a.db;
    o.run_id = std::stoll(a.target);
    o.out_dir = a.out.empty() ? "report_" + a.target : a.out;
  } else if (fs::is_directory(a.target) && a.db.empty() &&
             !fs::exists(fs::path(a.target) / "coopsim_runs.db")) {
    if (!fs::is_regular_file(fs::path(a.target) / "summary.json"))
      throw Error(a.target,
                  "neither a run store (coopsim_runs.db) nor a `coopsim run` output "
                  "folder (summary.json) here");
    server::FolderReportOptions f;
    f.run_dir = a.target;
    f.out_dir = a.out;
    if (!a.compare.empty()) {
      if (!fs::is_directory(a.compare))
        throw UsageError("report --compare",
                         "a run folder is compared with another run folder, "
                         "got '" +
                             a.compare + "'");
      f.compare_dir = a.compare;
    }
    print_files(server::write_folder_report(f));
    return;
  } else if (fs::is_directory(a.target)) {
    o.db_path = a.db.empty() ? (fs::path(a.target) / "coopsim_runs.db").string() : a.db;
    o.out_dir = a.out.empty() ? a.target : a.out;
    std::ifstream id_file(fs::path(a.target) / "run_id");
    if (id_file) id_file >> dir_run_id;
    if (id_file && !is_id(dir_run_id))
      throw Error(a.target + "/run_id", "not a run id: '" + dir_run_id + "'");
  } else {
    throw UsageError("report", "'" + a.target + "' is neither a run id nor a run folder");
  }
  if (!a.compare.empty() && !is_id(a.compare))
    throw UsageError("report --compare", "expected a run id, got '" + a.compare + "'");
  // Opening a missing file would create an empty store: say what is missing instead.
  if (!fs::is_regular_file(o.db_path)) throw Error(o.db_path, "no run store here (--db FILE)");
  if (!is_id(a.target)) {
    if (!dir_run_id.empty()) {
      o.run_id = std::stoll(dir_run_id);
    } else {
      const auto runs = server::RunStore(o.db_path).runs();
      if (runs.empty()) throw Error(o.db_path, "the run store holds no run");
      o.run_id = runs.front().id;
    }
  }
  if (!a.compare.empty()) o.compare_id = std::stoll(a.compare);
  print_files(server::write_report(o));
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto args = std::make_shared<ReportArgs>();
  auto* sub =
      app.add_subcommand("report", "Write report.md and SVG plots of a stored run or a run folder");
  sub->add_option("target", args->target,
                  "A run id (in --db), a folder with a run store, or a `coopsim run` output folder")
      ->required();
  sub->add_option("--db", args->db, "SQLite run store (default coopsim_runs.db)");
  sub->add_option("--out", args->out, "Output folder");
  sub->add_option("--compare", args->compare,
                  "Another run id (or, for a run folder, another run folder) to put side by side");
  sub->callback([args] { run_report(*args); });
}

}  // namespace coopsim::cli
