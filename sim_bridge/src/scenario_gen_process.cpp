#include "scenario_gen_process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "coopsim/common/error.hpp"

extern char** environ;

namespace coopsim::sim_bridge::detail {

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string joined(const std::vector<std::string>& argv) {
  std::string s;
  for (const auto& a : argv) s += (s.empty() ? "" : " ") + a;
  return s;
}

}  // namespace

void run_tool(const std::vector<std::string>& argv, const std::string& log_path,
              const std::string& where) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw Error(where, "cannot start '" + argv[0] + "': " + std::strerror(rc));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw Error(where, "waitpid failed for " + argv[0]);
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::string log = read_text(log_path);
    if (log.size() > 1500) log = "..." + log.substr(log.size() - 1500);
    const std::string how = WIFEXITED(status)
                                ? "exit status " + std::to_string(WEXITSTATUS(status))
                                : "killed by signal " + std::to_string(WTERMSIG(status));
    throw Error(where, "'" + joined(argv) + "' failed (" + how + "): " + log);
  }
}

void strip_header_comments(const std::string& xml_path) {
  std::string text = read_text(xml_path);
  std::string out;
  size_t i = 0;
  // Keep the XML declaration, drop every comment until the first element.
  while (i < text.size()) {
    const size_t lt = text.find('<', i);
    if (lt == std::string::npos) break;
    out.append(text, i, lt - i);
    if (text.compare(lt, 4, "<!--") == 0) {
      const size_t end = text.find("-->", lt);
      if (end == std::string::npos) break;
      i = end + 3;
      while (i < text.size() && (text[i] == '\n' || text[i] == '\r')) ++i;
      continue;
    }
    if (text.compare(lt, 2, "<?") == 0) {
      const size_t end = text.find("?>", lt);
      out.append(text, lt, end + 2 - lt);
      i = end + 2;
      continue;
    }
    out.append(text, lt, std::string::npos);
    i = text.size();
  }
  // Collapse blank lines the removed comments leave behind.
  std::string clean;
  for (size_t k = 0; k < out.size(); ++k) {
    if (out[k] == '\n' && !clean.empty() && clean.back() == '\n') continue;
    clean += out[k];
  }
  std::ofstream(xml_path, std::ios::binary | std::ios::trunc) << clean;
}

}  // namespace coopsim::sim_bridge::detail
