#include "coopsim/sim_bridge/traci_storage.hpp"

#include <cstring>

#include "coopsim/sim_bridge/traci_error.hpp"

namespace coopsim::sim_bridge::traci {

void TraciReader::fail(const std::string& what) const {
  throw TraciError(
      context_, what + " (at byte " + std::to_string(pos_) + " of " + std::to_string(size_) + ")");
}

void TraciReader::need(std::size_t n) const {
  if (n > size_ - pos_) {
    fail("truncated reply: need " + std::to_string(n) + " bytes, " + std::to_string(size_ - pos_) +
         " left");
  }
}

std::uint8_t TraciReader::u8() {
  need(1);
  return data_[pos_++];
}

std::int32_t TraciReader::i32() {
  need(4);
  const std::uint8_t* p = data_ + pos_;
  pos_ += 4;
  const std::uint32_t v = (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) |
                          (std::uint32_t{p[2]} << 8) | std::uint32_t{p[3]};
  return static_cast<std::int32_t>(v);
}

double TraciReader::f64() {
  need(8);
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = (v << 8) | data_[pos_ + i];
  pos_ += 8;
  double d;
  std::memcpy(&d, &v, sizeof d);
  return d;
}

std::string_view TraciReader::string() {
  const std::int32_t n = i32();
  if (n < 0) fail("negative string length " + std::to_string(n));
  need(static_cast<std::size_t>(n));
  std::string_view s(reinterpret_cast<const char*>(data_ + pos_), static_cast<std::size_t>(n));
  pos_ += static_cast<std::size_t>(n);
  return s;
}

TraciReader TraciReader::take(std::size_t n) {
  need(n);
  TraciReader sub(data_ + pos_, n, context_);
  pos_ += n;
  return sub;
}

std::size_t TraciReader::command_length() {
  std::size_t header = 1;
  std::int64_t len = u8();
  if (len == 0) {
    len = i32();
    header = 5;
  }
  // The length counts its own field and the id byte that follows.
  if (len < static_cast<std::int64_t>(header) + 1) {
    fail("command length " + std::to_string(len) + " shorter than its header");
  }
  const std::size_t payload = static_cast<std::size_t>(len) - header;
  need(payload);
  return payload;
}

void TraciWriter::i32(std::int32_t v) {
  const auto u = static_cast<std::uint32_t>(v);
  buf_.push_back(static_cast<std::uint8_t>(u >> 24));
  buf_.push_back(static_cast<std::uint8_t>(u >> 16));
  buf_.push_back(static_cast<std::uint8_t>(u >> 8));
  buf_.push_back(static_cast<std::uint8_t>(u));
}

void TraciWriter::f64(double v) {
  std::uint64_t u;
  std::memcpy(&u, &v, sizeof u);
  for (int i = 7; i >= 0; --i) buf_.push_back(static_cast<std::uint8_t>(u >> (8 * i)));
}

void TraciWriter::string(std::string_view s) {
  i32(static_cast<std::int32_t>(s.size()));
  buf_.insert(buf_.end(), s.begin(), s.end());
}

void TraciWriter::string_list(const std::vector<std::string>& list) {
  i32(static_cast<std::int32_t>(list.size()));
  for (const auto& s : list) string(s);
}

void TraciWriter::begin_command(std::uint8_t id) {
  command_start_ = buf_.size();
  // Reserve the extended header [0][i32]; shrunk in end_command() when it fits a byte.
  buf_.resize(buf_.size() + 5, 0);
  buf_.push_back(id);
}

void TraciWriter::end_command() {
  const std::size_t payload = buf_.size() - command_start_ - 5;  // id + payload
  if (payload + 1 <= 255) {
    buf_.erase(buf_.begin() + static_cast<std::ptrdiff_t>(command_start_),
               buf_.begin() + static_cast<std::ptrdiff_t>(command_start_ + 4));
    buf_[command_start_] = static_cast<std::uint8_t>(payload + 1);
  } else {
    const auto len = static_cast<std::uint32_t>(payload + 5);
    buf_[command_start_ + 1] = static_cast<std::uint8_t>(len >> 24);
    buf_[command_start_ + 2] = static_cast<std::uint8_t>(len >> 16);
    buf_[command_start_ + 3] = static_cast<std::uint8_t>(len >> 8);
    buf_[command_start_ + 4] = static_cast<std::uint8_t>(len);
  }
}

void TraciWriter::begin_message() {
  buf_.assign(4, 0);
}

const std::vector<std::uint8_t>& TraciWriter::finish() {
  const auto len = static_cast<std::uint32_t>(buf_.size());
  buf_[0] = static_cast<std::uint8_t>(len >> 24);
  buf_[1] = static_cast<std::uint8_t>(len >> 16);
  buf_[2] = static_cast<std::uint8_t>(len >> 8);
  buf_[3] = static_cast<std::uint8_t>(len);
  return buf_;
}

}  // namespace coopsim::sim_bridge::traci
