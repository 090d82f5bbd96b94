// DDS Security end to end through the CLI: `coopsim pki init` makes the folder, a
// secured `coopsim run` (identity run) equals the plain run of the same seed in every
// quality field and in perception.jsonl, and bad --dds-security folders (missing, a
// certificate of another CA) end the run with one line naming the file.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "coopsim/test_support/files.hpp"
#include "coopsim/test_support/paths.hpp"
#include "coopsim/test_support/process.hpp"
#include "coopsim/test_support/temp_dir.hpp"

namespace coopsim::jobs {
namespace {

namespace ts = test_support;
namespace fs = std::filesystem;
using nlohmann::json;

bool have_openssl() {
  return std::system("command -v openssl >/dev/null 2>&1") == 0;
}

std::vector<std::string> run_args(const std::string& out, const std::string& pki) {
  std::vector<std::string> a{ts::coopsim_binary(),
                             "run",
                             ts::scenario_manifest(),
                             "--steps",
                             "20",
                             "--seed",
                             "5",
                             "--comm-range",
                             "300",
                             "--png-frames",
                             "0",
                             "--no-progress",
                             "--out",
                             out};
  if (!pki.empty()) a.insert(a.end(), {"--dds-security", pki});
  return a;
}

std::string pki_init(const std::string& root, const std::string& name) {
  const std::string dir = root + "/" + name;
  const int rc = ts::wait_code(
      ts::spawn({ts::coopsim_binary(), "pki", "init", dir, "--cavs", "cav0,cav1,cav2,cav3,cav4"},
                root + "/" + name + ".log"));
  EXPECT_EQ(rc, 0) << ts::read_bytes(root + "/" + name + ".log");
  return dir;
}

// The last non-empty line of a log: what the CLI printed as its error.
std::string last_line(const std::string& text) {
  std::string t = text;
  while (!t.empty() && t.back() == '\n') t.pop_back();
  return t.substr(t.rfind('\n') == std::string::npos ? 0 : t.rfind('\n') + 1);
}

TEST(RunSecurity, SecuredRunEqualsThePlainRun) {
  if (!have_openssl()) GTEST_SKIP() << "openssl is not installed: no certificates to test with";
  const std::string root = ts::fresh_dir("jobs", "run_security");
  const std::string pki = pki_init(root, "pki");
  const std::string plain = root + "/plain", secured = root + "/secured";
  ASSERT_EQ(ts::wait_code(ts::spawn(run_args(plain, ""), root + "/plain.log")), 0)
      << ts::read_bytes(root + "/plain.log");
  ASSERT_EQ(ts::wait_code(ts::spawn(run_args(secured, pki), root + "/secured.log")), 0)
      << ts::read_bytes(root + "/secured.log");
  const json a = ts::read_json(plain + "/summary.json"),
             b = ts::read_json(secured + "/summary.json");
  EXPECT_EQ(b["dds"]["security"], "run");
  EXPECT_FALSE(a["dds"].contains("security"));
  for (const char* k : {"ap50", "ap70", "seg_iou", "frames_scored", "steps", "messages", "safety",
                        "invalid_dropped_total", "bridge_collisions"}) {
    SCOPED_TRACE(k);
    ASSERT_TRUE(a.contains(k) == b.contains(k));
    EXPECT_EQ(a.value(k, json()), b.value(k, json()));
  }
  EXPECT_GT(a["frames_scored"].get<int>(), 0);
  EXPECT_EQ(ts::read_bytes(plain + "/perception.jsonl"),
            ts::read_bytes(secured + "/perception.jsonl"));
  EXPECT_EQ(ts::read_bytes(plain + "/connectivity.jsonl"),
            ts::read_bytes(secured + "/connectivity.jsonl"));
}

TEST(RunSecurity, BadSecurityFoldersAreOneLineErrorsNamingTheFile) {
  if (!have_openssl()) GTEST_SKIP() << "openssl is not installed: no certificates to test with";
  const std::string root = ts::fresh_dir("jobs", "run_security_bad");
  const std::string missing = root + "/no_such_pki";
  ASSERT_EQ(ts::wait_code(ts::spawn(run_args(root + "/m", missing), root + "/m.log")), 1);
  const std::string m = last_line(ts::read_bytes(root + "/m.log"));
  EXPECT_NE(m.find(missing), std::string::npos) << m;
  EXPECT_NE(m.find("not a folder"), std::string::npos) << m;

  // The run's folder with the run identity's certificate and key from another CA.
  const std::string pki = pki_init(root, "pki"), other = pki_init(root, "other");
  for (const char* f : {"cert.pem", "key.pem"})
    fs::copy_file(other + "/run/" + f, pki + "/run/" + f, fs::copy_options::overwrite_existing);
  ASSERT_EQ(ts::wait_code(ts::spawn(run_args(root + "/c", pki), root + "/c.log")), 1);
  const std::string c = last_line(ts::read_bytes(root + "/c.log"));
  EXPECT_NE(c.find(pki + "/run/cert.pem"), std::string::npos) << ts::read_bytes(root + "/c.log");
  EXPECT_NE(c.find("refused by Cyclone's security plugins"), std::string::npos) << c;

  // pki init refuses to overwrite, and says so.
  ASSERT_EQ(ts::wait_code(ts::spawn({ts::coopsim_binary(), "pki", "init", pki, "--cavs", "cav0"},
                                    root + "/again.log")),
            1);
  EXPECT_NE(ts::read_bytes(root + "/again.log").find("already holds a PKI"), std::string::npos);
}

}  // namespace
}  // namespace coopsim::jobs
