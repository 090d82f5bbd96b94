// Forged checkpoints: the shipped core.pt with one thing changed in its zip container.
// Each is refused before libtorch reads it, in one line naming the file and the record;
// the unchanged file still loads (the positive control of every case).
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "coopsim/common/error.hpp"
#include "coopsim/core_model/model.hpp"
#include "coopsim/test_support/temp_dir.hpp"

using namespace coopsim;
using namespace coopsim::core_model;

namespace {

using Bytes = std::vector<char>;

Bytes read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return Bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::uint32_t le32(const Bytes& b, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = v << 8 | std::uint8_t(b[at + i]);
  return v;
}
void put32(Bytes& b, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b[at + i] = char(v >> (8 * i));
}

// Offset of the first central-directory entry (from the end record).
std::size_t first_directory_entry(const Bytes& b) {
  for (std::size_t at = b.size() - 22 + 1; at-- > 0;)
    if (le32(b, at) == 0x06054b50) return le32(b, at + 16);
  return 0;
}

std::size_t find(const Bytes& b, const std::string& text) {
  const auto it = std::search(b.begin(), b.end(), text.begin(), text.end());
  return it == b.end() ? std::string::npos : std::size_t(it - b.begin());
}

class ForgedCheckpoint : public ::testing::Test {
 protected:
  void SetUp() override {
    original_ = read_bytes(std::string(COOPSIM_SOURCE_DIR) + "/weights/core.pt");
    ASSERT_GT(original_.size(), 100000u);
  }

  // Writes `bytes` and returns the error loading it gives ("loaded" if none).
  std::string load_error(const Bytes& bytes) {
    const std::string path = dir_ / "forged.pt";
    std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
    CoreConfig c;
    c.method = Method::kCore;
    CoreModel model(c);
    try {
      model.load(path);
    } catch (const Error& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind(path, 0), 0u) << "names the file: " << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
      return msg;
    }
    return "loaded";
  }

  // Per test and process: ctest runs these tests in parallel, and one shared folder was
  // wiped by one test's TearDown while another wrote its forged.pt into it.
  const test_support::TempDir dir_;
  Bytes original_;
};

TEST_F(ForgedCheckpoint, TheShippedFileLoads) {
  EXPECT_EQ(load_error(original_), "loaded");
}

TEST_F(ForgedCheckpoint, ATruncatedFileIsRefused) {
  const Bytes half(original_.begin(), original_.begin() + original_.size() / 2);
  EXPECT_NE(load_error(half).find("no zip end-of-central-directory record"), std::string::npos);
}

TEST_F(ForgedCheckpoint, ARecordClaimingMoreThanTheFileHoldsIsRefused) {
  Bytes b = original_;
  const std::size_t entry = first_directory_entry(b);
  put32(b, entry + 20, 0x7fffffff);  // compressed size
  put32(b, entry + 24, 0x7fffffff);  // size: what torch would allocate for it
  EXPECT_NE(load_error(b).find("claims 2147483647 bytes past the end of the data"),
            std::string::npos);
}

TEST_F(ForgedCheckpoint, ACompressedRecordIsRefused) {
  Bytes b = original_;
  b[first_directory_entry(b) + 10] = 8;  // deflate
  EXPECT_NE(load_error(b).find("is compressed; coopsim checkpoints store tensor records"),
            std::string::npos);
}

TEST_F(ForgedCheckpoint, ARecordNameClimbingOutIsRefused) {
  Bytes b = original_;
  const std::size_t name = first_directory_entry(b) + 46;
  const std::string climbing = "best.pt/../a/0";  // as long as "best.pt/data/0"
  ASSERT_EQ(std::string(b.data() + name, climbing.size()), "best.pt/data/0");
  std::copy(climbing.begin(), climbing.end(), b.begin() + name);
  EXPECT_NE(load_error(b).find("not a checkpoint record name"), std::string::npos);
}

// A class body with a method: code the TorchScript loader would compile (and, as
// __setstate__, run while loading). Same length, so every offset stays valid.
TEST_F(ForgedCheckpoint, CodeDefiningAMethodIsRefusedBeforeLoading) {
  Bytes b = original_;
  const std::size_t at = find(b, "class Module(Module):\n  __parameters__");
  ASSERT_NE(at, std::string::npos);
  const std::string forged = "def __setstate__(s):\n";  // 21 bytes, as "class Module(Module):"
  std::copy(forged.begin(), forged.end(), b.begin() + at);
  const std::string msg = load_error(b);
  EXPECT_NE(msg.find("defines a method"), std::string::npos) << msg;
  EXPECT_NE(msg.find("/code/"), std::string::npos) << "names the record: " << msg;
}

TEST_F(ForgedCheckpoint, BytesThatAreNoZipAreRefused) {
  EXPECT_NE(load_error(Bytes(4096, 'x')).find("no zip end-of-central-directory"),
            std::string::npos);
  EXPECT_NE(load_error(Bytes(10, 'x')).find("too short for a zip"), std::string::npos);
}

}  // namespace
