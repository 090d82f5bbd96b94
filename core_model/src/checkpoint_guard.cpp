#include "checkpoint_guard.hpp"

#include <cstdint>
#include <fstream>
#include <regex>
#include <vector>

#include <zlib.h>

#include "coopsim/common/error.hpp"

namespace coopsim::core_model {

namespace {

constexpr std::uint32_t kEndOfCentralDirSig = 0x06054b50;
constexpr std::uint32_t kCentralDirSig = 0x02014b50;
constexpr std::uint32_t kLocalHeaderSig = 0x04034b50;
constexpr std::size_t kEndOfCentralDirBytes = 22, kCentralDirBytes = 46, kLocalHeaderBytes = 30;
constexpr std::size_t kMaxZipComment = 0xffff;

std::uint32_t le16(const std::vector<char>& b, std::size_t at) {
  return std::uint32_t(std::uint8_t(b[at])) | std::uint32_t(std::uint8_t(b[at + 1])) << 8;
}
std::uint32_t le32(const std::vector<char>& b, std::size_t at) {
  return le16(b, at) | le16(b, at + 2) << 16;
}

// The end-of-central-directory record: the last signature within the comment's reach.
std::size_t find_end_record(const std::vector<char>& b, const std::string& path) {
  if (b.size() < kEndOfCentralDirBytes) throw Error(path, "not a checkpoint (too short for a zip)");
  const std::size_t lowest = b.size() > kEndOfCentralDirBytes + kMaxZipComment
                                 ? b.size() - kEndOfCentralDirBytes - kMaxZipComment
                                 : 0;
  for (std::size_t at = b.size() - kEndOfCentralDirBytes + 1; at-- > lowest;) {
    if (le32(b, at) == kEndOfCentralDirSig) return at;
  }
  throw Error(path, "not a checkpoint (no zip end-of-central-directory record)");
}

// A code record as text: stored ones as they are, deflated ones (torch compresses the
// larger class files) inflated up to their declared size, never beyond.
std::string record_text(const char* data, std::uint32_t packed, std::uint32_t method,
                        std::uint32_t size, const std::string& where) {
  if (method == 0) return std::string(data, size);
  constexpr std::uint32_t kMaxCodeBytes = 16u << 20;  // the shipped class files are < 1 KB
  if (size > kMaxCodeBytes) throw Error(where, "code record of " + std::to_string(size) + " bytes");
  std::string out(size, '\0');
  z_stream z{};
  if (inflateInit2(&z, -MAX_WBITS) != Z_OK) throw Error(where, "cannot inflate");
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data));
  z.avail_in = packed;
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = size;
  const int rc = inflate(&z, Z_FINISH);
  const bool whole = rc == Z_STREAM_END && z.total_out == size;
  inflateEnd(&z);
  if (!whole) throw Error(where, "deflated data does not inflate to its declared size");
  return out;
}

}  // namespace

void check_checkpoint_container(const std::string& path) {
  // The file is under the checkpoint size cap (checked before): read it whole.
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path, "cannot open checkpoint");
  const std::vector<char> b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t end = find_end_record(b, path);
  const std::uint32_t entries = le16(b, end + 10), cd_size = le32(b, end + 12),
                      cd_offset = le32(b, end + 16);
  if (le16(b, end + 4) != 0 || le16(b, end + 6) != 0 || entries != le16(b, end + 8))
    throw Error(path, "not a checkpoint (a multi-disk zip)");
  if (entries == 0xffff || cd_offset == 0xffffffffu)
    throw Error(path, "not a checkpoint (zip64: coopsim checkpoints are under 1 GiB)");
  if (std::uint64_t(cd_offset) + cd_size > end)
    throw Error(path, "corrupt checkpoint: the zip directory reaches past its end record");

  static const std::regex method_def(R"((^|\n)[ \t]*def[ \t])");
  std::string top;
  std::size_t at = cd_offset;
  for (std::uint32_t i = 0; i < entries; ++i) {
    if (at + kCentralDirBytes > end || le32(b, at) != kCentralDirSig)
      throw Error(path,
                  "corrupt checkpoint: zip directory entry " + std::to_string(i) + " is broken");
    const std::uint32_t method = le16(b, at + 10), packed = le32(b, at + 20),
                        size = le32(b, at + 24), name_len = le16(b, at + 28),
                        extra_len = le16(b, at + 30), comment_len = le16(b, at + 32),
                        local = le32(b, at + 42);
    if (at + kCentralDirBytes + name_len > end)
      throw Error(path,
                  "corrupt checkpoint: zip directory entry " + std::to_string(i) + " is broken");
    const std::string name(b.data() + at + kCentralDirBytes, name_len);
    const std::string where = path + ": record '" + name + "'";
    at += kCentralDirBytes + name_len + extra_len + comment_len;

    const std::size_t slash = name.find('/');
    if (slash == std::string::npos || name.find("..") != std::string::npos || name[0] == '/')
      throw Error(where, "not a checkpoint record name");
    if (top.empty()) top = name.substr(0, slash);
    if (name.compare(0, slash, top) != 0)
      throw Error(where, "outside the archive's folder '" + top + "'");
    const bool code = name.find("/code/") != std::string::npos;
    // Tensor data and pickles are stored as they are (torch maps them); only code is
    // deflated, and its size is checked when it is inflated below.
    if (!(method == 0 && packed == size) && !(code && method == 8))
      throw Error(where, "is compressed; coopsim checkpoints store tensor records as they are");
    if (std::uint64_t(local) + kLocalHeaderBytes > cd_offset || le32(b, local) != kLocalHeaderSig)
      throw Error(where, "points at no local zip header");
    const std::uint64_t data =
        std::uint64_t(local) + kLocalHeaderBytes + le16(b, local + 26) + le16(b, local + 28);
    if (data + packed > cd_offset)
      throw Error(where, "claims " + std::to_string(packed) + " bytes past the end of the data");
    // Class bodies of attribute-only modules have no `def`: a method here is code that
    // the TorchScript loader would compile, and a __setstate__ it would run.
    const bool py = code && name.size() > 3 && name.compare(name.size() - 3, 3, ".py") == 0;
    if (py &&
        std::regex_search(record_text(b.data() + data, packed, method, size, where), method_def))
      throw Error(where,
                  "defines a method; coopsim checkpoints hold tensors and attributes only, "
                  "refused before loading (a forged or foreign TorchScript file?)");
  }
}

}  // namespace coopsim::core_model
