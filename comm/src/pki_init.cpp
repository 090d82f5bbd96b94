// `coopsim pki init` (pki.hpp): openssl as a child process for every key, certificate
// and signature. EC P-256 keys: Cyclone's auth plugin supports them next to RSA-2048,
// and they make handshakes and key generation several times cheaper.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "coopsim/comm/dds_security.hpp"
#include "coopsim/comm/pki.hpp"
#include "coopsim/comm/topics.hpp"
#include "coopsim/common/error.hpp"

extern char** environ;

namespace coopsim::comm {

namespace fs = std::filesystem;

namespace {

const char* const kWhere = "coopsim pki init";

// The openssl binary as given, or found on PATH; "" if there is none.
std::string find_openssl(const std::string& name) {
  if (name.find('/') != std::string::npos) return ::access(name.c_str(), X_OK) == 0 ? name : "";
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string d; std::getline(dirs, d, ':');) {
    const std::string p = (d.empty() ? "." : d) + "/" + name;
    if (::access(p.c_str(), X_OK) == 0 && fs::is_regular_file(p)) return p;
  }
  return "";
}

std::string last_line(const std::string& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

// Runs openssl with `args` (output to `log`); throws naming the step and openssl's
// last line on failure.
void openssl(const std::string& exe, const std::vector<std::string>& args, const fs::path& log,
             const std::string& step) {
  std::vector<std::string> argv{exe};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> cargs;
  for (auto& a : argv) cargs.push_back(a.data());
  cargs.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, exe.c_str(), &fa, nullptr, cargs.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw Error(std::string(kWhere) + ": " + exe, "cannot start openssl");
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string why = last_line(log.string());
    throw Error(std::string(kWhere) + ": openssl " + args[0] + " (" + step + ")",
                why.empty() ? "failed with status " + std::to_string(status) : why);
  }
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
  if (!out.flush()) throw Error(std::string(kWhere) + ": " + p.string(), "cannot write");
}

void check(const PkiConfig& c) {
  if (c.dir.empty()) throw UsageError(kWhere, "name the folder to make");
  if (c.cavs.empty()) throw UsageError(std::string(kWhere) + ": --cavs", "name the CAV ids");
  if (c.validity_days < 1 || c.validity_days > 36500)
    throw UsageError(std::string(kWhere) + ": --validity-days", "must be in [1, 36500]");
  std::set<std::string> seen;
  for (const std::string& id : c.cavs) {
    if (const std::string why = security_name_problem(id); !why.empty())
      throw UsageError(std::string(kWhere) + ": --cavs", "'" + id + "': " + why);
    if (id == "bridge" || id == "server" || id == "run" || id == "ca")
      throw UsageError(std::string(kWhere) + ": --cavs", "'" + id + "' is a reserved identity");
    if (!seen.insert(id).second)
      throw UsageError(std::string(kWhere) + ": --cavs", "'" + id + "' named twice");
  }
}

}  // namespace

std::vector<std::string> pki_init(const PkiConfig& c) {
  check(c);
  const std::string exe = find_openssl(c.openssl);
  if (exe.empty())
    throw Error(std::string(kWhere) + ": " + c.openssl,
                "openssl not found (Debian: apt-get install openssl)");
  const fs::path dir = fs::absolute(c.dir).lexically_normal();
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) throw Error(std::string(kWhere) + ": " + c.dir, "not a folder");
    if (fs::exists(dir / "ca.pem", ec))
      throw Error(
          std::string(kWhere) + ": " + c.dir,
          "already holds a PKI (ca.pem); not overwritten: remove it or choose another folder");
    if (!fs::is_empty(dir, ec))
      throw Error(std::string(kWhere) + ": " + c.dir, "folder is not empty; not overwritten");
  }
  const fs::path tmp = dir.string() + ".partial-" + std::to_string(::getpid());
  fs::remove_all(tmp, ec);
  if (!fs::create_directories(tmp, ec) || ec)
    throw Error(std::string(kWhere) + ": " + c.dir,
                "cannot create a folder there (" + tmp.string() + ": " + ec.message() + ")");
  const fs::path log = tmp / "openssl.log";
  const std::string days = std::to_string(c.validity_days);
  const std::vector<std::string> ec_key{"-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1",
                                        "-nodes"};
  const auto p = [&](const fs::path& f) { return (tmp / f).string(); };
  try {
    std::vector<std::string> a{"req", "-x509"};
    a.insert(a.end(), ec_key.begin(), ec_key.end());
    a.insert(a.end(), {"-keyout", p("ca.key"), "-out", p("ca.pem"), "-days", days, "-subj",
                       "/O=coopsim/CN=coopsim CA", "-addext", "basicConstraints=critical,CA:TRUE"});
    openssl(exe, a, log, "CA");
    const auto sign = [&](const fs::path& xml, const fs::path& p7s, const std::string& what) {
      openssl(exe,
              {"smime", "-sign", "-text", "-in", p(xml), "-out", p(p7s), "-signer", p("ca.pem"),
               "-inkey", p("ca.key")},
              log, what);
    };
    write_text(tmp / "governance.xml", governance_xml());
    sign("governance.xml", "governance.p7s", "governance");

    std::vector<std::string> names{"bridge", "server", "run"};
    names.insert(names.end(), c.cavs.begin(), c.cavs.end());
    int serial = 1;
    for (const std::string& n : names) {
      fs::create_directory(tmp / n);
      std::vector<std::string> r{"req", "-new"};
      r.insert(r.end(), ec_key.begin(), ec_key.end());
      r.insert(r.end(), {"-keyout", p(n + "/key.pem"), "-out", p(n + "/req.csr"), "-subj",
                         "/O=coopsim/CN=" + n});
      openssl(exe, r, log, n + " key");
      openssl(exe,
              {"x509", "-req", "-in", p(n + "/req.csr"), "-CA", p("ca.pem"), "-CAkey", p("ca.key"),
               "-set_serial", std::to_string(++serial), "-days", days, "-out", p(n + "/cert.pem")},
              log, n + " certificate");
      fs::remove(tmp / n / "req.csr", ec);
      std::vector<std::string> topics, partitions;
      if (n == "bridge" || n == "run") {
        topics.emplace_back(topic_spec(Topic::world).name);
        partitions.push_back("bridge");
      }
      if (n == "run" || (n != "bridge" && n != "server")) {
        const auto cav = cav_publish_topics();
        topics.insert(topics.end(), cav.begin(), cav.end());
        if (n == "run")
          partitions.insert(partitions.end(), c.cavs.begin(), c.cavs.end());
        else
          partitions.push_back(n);
      }
      write_text(tmp / n / "permissions.xml",
                 permissions_xml(n, topics, partitions, c.validity_days));
      sign(n + "/permissions.xml", n + "/permissions.p7s", n + " permissions");
    }
    fs::remove(log, ec);
    // rename(2) replaces an empty folder, so an empty DIR made by the user is fine too.
    fs::rename(tmp, dir, ec);
    if (ec) throw Error(std::string(kWhere) + ": " + c.dir, "cannot create (" + ec.message() + ")");
    return names;
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
}

}  // namespace coopsim::comm
