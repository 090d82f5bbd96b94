// Running out of memory is reported as such, with the command that was running, not as
// a bare "std::bad_alloc". The real light binary under a growing address-space limit
// (ulimit -v): some limits let it start but not finish rendering. Before, the CLI
// printed "coopsim: error: std::bad_alloc", or aborted when the options' own set-up ran
// out.
#include <gtest/gtest.h>

#include <string>

#include "coopsim/test_support/paths.hpp"
#include "coopsim/test_support/process.hpp"
#include "coopsim/test_support/temp_dir.hpp"

namespace coopsim {
namespace {

TEST(OutOfMemoryCli, NamesTheCommandInsteadOfABareBadAlloc) {
  const test_support::TempDir dir;
  const std::string args = "world render --net " + test_support::source_dir() +
                           "/tests/data/tiny.net.xml --out " + dir.str() + " --m-per-px 0.001";
  int out_of_memory_runs = 0;
  for (int limit_mb = 16; limit_mb <= 256; limit_mb += 2) {
    const std::string limit = "ulimit -v " + std::to_string(limit_mb * 1024) + ";";
    // Too little to load the libraries or run the static initialisers (no handler can
    // run there) is no test of the message: `coopsim version` must start first.
    if (test_support::run_coopsim("version", limit).rc != 0) continue;
    const auto r = test_support::run_coopsim(args, limit);
    if (r.rc == 0) break;  // enough memory from here on
    // Just above the start-up limit even the unwinder may find no memory (std::terminate,
    // rc 134): no handler is reached. Once one limit reached it, all higher must too.
    if (r.rc == 134 && out_of_memory_runs == 0) continue;
    EXPECT_EQ(r.rc, 1) << r.output;
    EXPECT_NE(r.output.find("coopsim: error: out of memory while running `coopsim world render`"),
              std::string::npos)
        << "at " << limit_mb << " MB: " << r.output;
    ++out_of_memory_runs;
  }
  EXPECT_GT(out_of_memory_runs, 0) << "no address-space limit made the render run out of memory";
}

}  // namespace
}  // namespace coopsim
