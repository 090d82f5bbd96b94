// Columns of `runs` that came after the first stores: one migration path for old and
// new files (the schema creates the first columns, this adds the rest).
#include <sqlite3.h>

#include "coopsim/server/run_store.hpp"
#include "run_store_stmt.hpp"

namespace coopsim::server {

namespace {

struct Column {
  const char* name;
  const char* ddl;
};

// In the order they came: the writer process, then the machine.
const Column kLaterColumns[] = {
    {"writer_pid", "ALTER TABLE runs ADD COLUMN writer_pid INTEGER NOT NULL DEFAULT 0;"},
    {"writer_host", "ALTER TABLE runs ADD COLUMN writer_host TEXT NOT NULL DEFAULT '';"},
    {"writer_start", "ALTER TABLE runs ADD COLUMN writer_start TEXT NOT NULL DEFAULT '';"},
    {"machine_fingerprint",
     "ALTER TABLE runs ADD COLUMN machine_fingerprint TEXT NOT NULL DEFAULT '';"},
    {"machine_json", "ALTER TABLE runs ADD COLUMN machine_json TEXT NOT NULL DEFAULT '';"},
};

}  // namespace

// IMMEDIATE, so two processes opening an old store at once add each column once.
void RunStore::add_columns() {
  exec("BEGIN IMMEDIATE;");
  try {
    for (const Column& c : kLaterColumns) {
      bool has = false;
      {
        Stmt s(db_, path_, "SELECT 1 FROM pragma_table_info('runs') WHERE name = ?");
        s.bind(1, std::string(c.name));
        has = s.step();
      }
      if (!has) exec(c.ddl);
    }
    exec("COMMIT;");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK;", nullptr, nullptr, nullptr);
    throw;
  }
}

}  // namespace coopsim::server
