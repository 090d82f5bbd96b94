// DDS Security with Cyclone's built-in plugins, on real participants over loopback and
// real certificates made by pki_init (openssl) under the build tree: a plain peer in
// another process neither hears a secured participant nor gets heard; a CAV identity
// cannot publish in another CAV's partition; a missing folder and another CA's
// certificate are one-line errors naming the file. Domains 116-119 and 122 of the comm
// range.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "coopsim/comm/dds_security.hpp"
#include "coopsim/comm/endpoint.hpp"
#include "coopsim/comm/pki.hpp"
#include "coopsim/common/error.hpp"
#include "test_messages.hpp"

using namespace coopsim;
using namespace coopsim::comm;
using coopsim::comm::testing::make_features;
namespace fs = std::filesystem;

namespace {

constexpr const char* kTag = "coopsim-comm-security-tests";

bool have_openssl() {
  return std::system("command -v openssl >/dev/null 2>&1") == 0;
}

// One PKI (and one of another CA) for the whole suite: key generation is the slow part.
class DdsSecurity : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!have_openssl()) return;
    root_ = std::string(COOPSIM_BINARY_DIR) + "/test_tmp/dds_security_" + std::to_string(getpid());
    fs::remove_all(root_);
    fs::create_directories(root_);
    pki_init(PkiConfig{root_ + "/pki", {"cav_0", "cav_1"}});
    pki_init(PkiConfig{root_ + "/other", {"cav_0"}});
  }
  static void TearDownTestSuite() {
    if (!root_.empty()) fs::remove_all(root_);
  }
  void SetUp() override {
    if (!have_openssl()) GTEST_SKIP() << "openssl is not installed: no certificates to test with";
  }
  static ParticipantConfig secured(uint32_t domain, const std::string& identity,
                                   const std::string& dir = "") {
    ParticipantConfig c;
    c.domain_id = domain;
    c.domain_tag = kTag;
    c.security = {dir.empty() ? root_ + "/pki" : dir, identity};
    return c;
  }
  static std::string root_;
};
std::string DdsSecurity::root_;

// comm_secure_peer in the background; finish() returns its "wrote W received R" line.
struct Peer {
  FILE* out = nullptr;
  Peer(uint32_t domain, int seconds, const std::string& owner, const std::string& pki = "",
       const std::string& identity = "") {
    std::string cmd = std::string(COOPSIM_BINARY_DIR) + "/bin/comm_secure_peer " +
                      std::to_string(domain) + " " + kTag + " " + std::to_string(seconds) + " " +
                      owner;
    if (!pki.empty()) cmd += " " + pki + " " + identity;
    out = popen((cmd + " 2>&1").c_str(), "r");
  }
  std::pair<int, std::string> finish() {
    std::string text;
    char buf[512];
    while (out && fgets(buf, sizeof buf, out)) text += buf;
    const int status = out ? pclose(out) : -1;
    out = nullptr;
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text};
  }
};

// Writes as `owner` and reads for `seconds`; the number of samples heard from others.
int64_t exchange(Participant& p, const std::string& owner, int seconds) {
  Writer<FeatureMsg> w(p, owner);
  Reader<FeatureMsg> r(p);
  std::vector<FeatureMsg> got;
  int64_t heard = 0;
  const auto end = Clock::now() + std::chrono::seconds(seconds);
  for (int64_t step = 1; Clock::now() < end; ++step) {
    w.write(make_features(owner, step, 16, 1));
    r.wait(std::chrono::milliseconds(20));
    got.clear();
    r.take_all(got);
    for (const auto& m : got) heard += m.sender != owner;
  }
  return heard;
}

long received_of(const std::string& line) {
  const auto at = line.find("received ");
  return at == std::string::npos ? -1 : std::stol(line.substr(at + 9));
}

}  // namespace

TEST_F(DdsSecurity, PkiInitRefusesToOverwriteAndNamesTheFolder) {
  try {
    pki_init(PkiConfig{root_ + "/pki", {"cav_0"}});
    FAIL() << "a second pki init into the same folder must be refused";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(root_ + "/pki"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("already holds a PKI"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_regular_file(root_ + "/pki/cav_1/permissions.p7s"));
  EXPECT_THROW(pki_init(PkiConfig{root_ + "/x", {"cav*"}}), UsageError);  // a pattern char
  EXPECT_THROW(pki_init(PkiConfig{root_ + "/x", {"bridge"}}), UsageError);
  EXPECT_FALSE(fs::exists(root_ + "/x"));
}

TEST_F(DdsSecurity, SecuredPeersOfOneCaTalkAcrossProcesses) {
  // The control for the next test: the same peer, secured as cav_0, is heard and hears.
  Participant p(secured(116, "cav_1"));
  Peer peer(116, 4, "cav_0", root_ + "/pki", "cav_0");
  const int64_t heard = exchange(p, "cav_1", 4);
  const auto [rc, out] = peer.finish();
  ASSERT_EQ(rc, 0) << out;
  EXPECT_GT(heard, 0);
  EXPECT_GT(received_of(out), 0) << out;
}

TEST_F(DdsSecurity, PlainPeerTalksToAPlainParticipant) {
  // The control for the next test: unsecured on both sides, the plain peer is heard and
  // hears (domain 122: the secured domains of this process must not hold a plain one,
  // since Cyclone matches participants of one process without security checks).
  ParticipantConfig c;
  c.domain_id = 122;
  c.domain_tag = kTag;
  c.owner_partitions = true;
  Participant p(c);
  Peer peer(122, 4, "cav_0");
  const int64_t heard = exchange(p, "cav_1", 4);
  const auto [rc, out] = peer.finish();
  ASSERT_EQ(rc, 0) << out;
  EXPECT_GT(heard, 0);
  EXPECT_GT(received_of(out), 0) << out;
}

TEST_F(DdsSecurity, PlainPeerNeitherReadsNorWritesASecuredParticipant) {
  const uint64_t rejected_before = security_rejections();
  Participant p(secured(117, "cav_1"));
  // The plain peer writes as cav_0 in partition cav_0 and reads "*", like a secured one.
  Peer peer(117, 4, "cav_0");
  const int64_t heard = exchange(p, "cav_1", 4);
  const auto [rc, out] = peer.finish();
  ASSERT_EQ(rc, 0) << out;
  EXPECT_EQ(heard, 0) << "the secured reader took samples of an unauthenticated writer";
  EXPECT_EQ(received_of(out), 0) << "the plain peer read a secured writer: " << out;
  std::printf("security rejections counted: %llu\n",
              static_cast<unsigned long long>(security_rejections() - rejected_before));
}

TEST_F(DdsSecurity, PeerOfAnotherCaIsRejectedWithoutStoppingUs) {
  // A peer whose own PKI is consistent but another CA's: the handshake fails, nothing
  // is exchanged, and the participant goes on (Cyclone 0.10 logs a failed handshake
  // only in its discovery trace, so security_rejections() may not count it).
  Participant p(secured(119, "cav_1"));
  Peer peer(119, 4, "cav_0", root_ + "/other", "cav_0");
  const int64_t heard = exchange(p, "cav_1", 4);
  const auto [rc, out] = peer.finish();
  ASSERT_EQ(rc, 0) << out;
  EXPECT_EQ(heard, 0);
  EXPECT_EQ(received_of(out), 0) << out;
  EXPECT_NO_THROW(exchange(p, "cav_1", 1));
}

TEST_F(DdsSecurity, CavCannotPublishAsAnotherCav) {
  Participant p(secured(118, "cav_1"));
  // Access control refuses the writer itself: Cyclone checks the partition of a local
  // writer against the identity's permissions before it exists.
  try {
    Writer<FeatureMsg> forged(p, "cav_0");
    FAIL() << "cav_1 created a writer in cav_0's partition";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("identity cav_1"), std::string::npos) << m;
    EXPECT_NE(m.find("may not publish coopsim_features in partition 'cav_0'"), std::string::npos)
        << m;
  }
  EXPECT_NO_THROW(Writer<FeatureMsg> own(p, "cav_1"));
  EXPECT_THROW(Writer<WorldMsg> world(p, "bridge"), Error);  // only the bridge's
  // The same forgery from another process fails there (exit 3), so nothing is sent.
  Peer peer(118, 2, "cav_0", root_ + "/pki", "cav_1");
  const auto [rc, out] = peer.finish();
  EXPECT_EQ(rc, 3) << out;
  EXPECT_NE(out.find("may not publish"), std::string::npos) << out;
}

TEST_F(DdsSecurity, MissingFolderIsOneLineNamingIt) {
  const std::string dir = root_ + "/no_such_pki";
  try {
    Participant p(secured(119, "cav_0", dir));
    FAIL() << "a missing security folder must be an error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(dir), std::string::npos) << m;
    EXPECT_NE(m.find("not a folder"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
  try {
    Participant p(secured(119, "cav_9"));
    FAIL() << "an identity the folder does not hold must be an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no identity 'cav_9'"), std::string::npos) << e.what();
  }
}

TEST_F(DdsSecurity, CertificateOfAnotherCaIsRefusedNamingTheFile) {
  // A copy of the run's folder whose cav_0 holds the other CA's certificate and key.
  const std::string mixed = root_ + "/mixed";
  fs::remove_all(mixed);
  fs::copy(root_ + "/pki", mixed, fs::copy_options::recursive);
  for (const char* f : {"cert.pem", "key.pem"})
    fs::copy_file(root_ + "/other/cav_0/" + f, mixed + "/cav_0/" + f,
                  fs::copy_options::overwrite_existing);
  try {
    Participant p(secured(119, "cav_0", mixed));
    FAIL() << "a certificate of another CA must be refused";
  } catch (const Error& e) {
    const std::string m = e.what();
    std::printf("error: %s\n", m.c_str());
    EXPECT_NE(m.find(mixed + "/cav_0/cert.pem"), std::string::npos) << m;
    EXPECT_NE(m.find("refused by Cyclone's security plugins"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}
