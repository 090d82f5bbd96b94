// `coopsim stress --hosts N`: N network namespaces as N hosts, as the two-host test does
// (tests/jobs/run_netns_test.cpp), joined by a Linux bridge in the first namespace so
// that every pair reaches every other: ns i has veth end s<pid>h<i> with 10.79.0.<i+1>.
// DDS runs on those interfaces with unicast peers (every host's address). Needs root /
// CAP_NET_ADMIN and iproute2; a failing command is an Error naming it and its output.
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "coopsim/common/error.hpp"
#include "stress_parts.hpp"

namespace coopsim::jobs::stress {

NetnsHosts::NetnsHosts(int hosts, const std::string& log) : log_(log) {
  const std::string id = std::to_string(::getpid() % 100000);
  const std::string hub = "coopsim_s" + id + "_0", br = "sbr" + id;
  try {
    for (int i = 0; i < hosts; ++i) {
      names_.push_back("coopsim_s" + id + "_" + std::to_string(i));
      run("ip netns add " + names_.back());
    }
    run("ip -n " + hub + " link add " + br + " type bridge");
    run("ip -n " + hub + " link set " + br + " up");
    for (int i = 0; i < hosts; ++i) {
      const std::string inside = "s" + id + "h" + std::to_string(i);  // <= 15 characters
      const std::string outside = "s" + id + "b" + std::to_string(i);
      ifaces_.push_back(inside);
      run("ip link add " + inside + " netns " + names_[i] + " type veth peer name " + outside +
          " netns " + hub);
      run("ip -n " + hub + " link set " + outside + " master " + br);
      run("ip -n " + hub + " link set " + outside + " up");
      run("ip -n " + names_[i] + " addr add 10.79.0." + std::to_string(i + 1) + "/24 dev " +
          inside);
      run("ip -n " + names_[i] + " link set " + inside + " up");
      run("ip -n " + names_[i] + " link set lo up");
    }
  } catch (...) {
    for (const std::string& n : names_)
      std::system(("ip netns delete " + n + " 2>/dev/null").c_str());
    throw;
  }
}

NetnsHosts::~NetnsHosts() {
  for (const std::string& n : names_)
    if (std::system(("ip netns delete " + n + " >>" + log_ + " 2>&1").c_str()) != 0) {
      // the namespace may be gone already; nothing else to do at teardown
    }
}

std::string NetnsHosts::peers() const {
  std::string s;
  for (size_t i = 0; i < names_.size(); ++i)
    s += (i ? "," : "") + std::string("10.79.0.") + std::to_string(i + 1);
  return s;
}

void NetnsHosts::run(const std::string& cmd) {
  const int rc = std::system((cmd + " >" + log_ + ".last 2>&1").c_str());
  if (rc == 0) return;
  std::ifstream f(log_ + ".last");
  std::stringstream ss;
  ss << f.rdbuf();
  throw Error("coopsim stress --hosts", "`" + cmd + "` failed: " + ss.str());
}

}  // namespace coopsim::jobs::stress
