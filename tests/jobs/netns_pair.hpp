#pragma once
// Two network namespaces joined by a veth pair (10.77.0.1 <-> 10.77.0.2): the "two
// hosts" of the distributed-run tests. Needs root / CAP_NET_ADMIN and iproute2's `ip`;
// create() names the first setup command that failed (the tests then skip). The
// namespaces (and the veth with them) are deleted when the object goes.
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace coopsim::jobs::testing {

// Runs `cmd` with its output in `log`; returns the exit code.
inline int shell(const std::string& cmd, const std::string& log) {
  const int rc = std::system((cmd + " >" + log + " 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : 128;
}

inline std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// Two namespaces and the veth between them; deletes what it created (deleting a
// namespace deletes its veth end, and with it the pair).
class NetnsPair {
 public:
  explicit NetnsPair(const std::string& dir) : log_(dir + "/ip.log") {
    const std::string id = std::to_string(::getpid() % 100000);
    a_ = "coopsim_a" + id;
    b_ = "coopsim_b" + id;
    veth_a_ = "cpsa" + id;  // interface names: at most 15 characters
    veth_b_ = "cpsb" + id;
  }
  ~NetnsPair() {
    for (const std::string& ns : created_) shell("ip netns delete " + ns, log_ + ".cleanup");
  }
  // The first command that failed with its output, or "" when all worked.
  std::string create() {
    if (!run("ip netns add " + a_)) return failed_;
    created_.push_back(a_);
    if (!run("ip netns add " + b_)) return failed_;
    created_.push_back(b_);
    for (const std::string& c :
         {"ip link add " + veth_a_ + " type veth peer name " + veth_b_,
          "ip link set " + veth_a_ + " netns " + a_, "ip link set " + veth_b_ + " netns " + b_,
          "ip -n " + a_ + " addr add 10.77.0.1/24 dev " + veth_a_,
          "ip -n " + b_ + " addr add 10.77.0.2/24 dev " + veth_b_,
          "ip -n " + a_ + " link set " + veth_a_ + " up",
          "ip -n " + b_ + " link set " + veth_b_ + " up", "ip -n " + a_ + " link set lo up",
          "ip -n " + b_ + " link set lo up"})
      if (!run(c)) return failed_;
    return "";
  }
  const std::string& a() const { return a_; }
  const std::string& b() const { return b_; }
  const std::string& veth_a() const { return veth_a_; }
  const std::string& veth_b() const { return veth_b_; }

 private:
  bool run(const std::string& cmd) {
    const int rc = shell(cmd, log_);
    if (rc == 0) return true;
    failed_ = "`" + cmd + "` failed (exit " + std::to_string(rc) + "): " + slurp(log_);
    return false;
  }
  std::string log_, a_, b_, veth_a_, veth_b_, failed_;
  std::vector<std::string> created_;
};

}  // namespace coopsim::jobs::testing
