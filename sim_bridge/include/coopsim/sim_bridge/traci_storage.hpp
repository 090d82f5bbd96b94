#pragma once
// Byte-level TraCI encoding: big-endian integers, IEEE doubles, int32-length strings.
//
// TraciReader never reads outside its span: every read checks the remaining bytes
// first and throws TraciError ("truncated ...") instead. Strings come back as views
// into the reader's buffer (no copy); they live as long as that buffer.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "coopsim/common/geometry.hpp"

namespace coopsim::sim_bridge::traci {

class TraciReader {
 public:
  TraciReader() = default;
  TraciReader(const std::uint8_t* data, std::size_t size, const char* context = "reply")
      : data_(data), size_(size), context_(context) {}

  std::size_t remaining() const { return size_ - pos_; }
  std::size_t position() const { return pos_; }
  bool at_end() const { return pos_ == size_; }
  const char* context() const { return context_; }

  std::uint8_t u8();
  std::int32_t i32();
  double f64();
  std::string_view string();
  // A reader over the next `n` bytes, which this reader skips.
  TraciReader take(std::size_t n);
  void skip(std::size_t n) { take(n); }
  // A reader over bytes [begin, end) already passed by this reader.
  TraciReader passed(std::size_t begin) const {
    return TraciReader(data_ + begin, pos_ - begin, context_);
  }
  void set_context(const char* context) { context_ = context; }

  // Command framing: `[u8 len]` or `[0][i32 len]`, len counting itself; returns the
  // payload length (after the length field), checked against the bytes left.
  std::size_t command_length();

  [[noreturn]] void fail(const std::string& what) const;

 private:
  void need(std::size_t n) const;

  const std::uint8_t* data_ = nullptr;
  std::size_t size_ = 0, pos_ = 0;
  const char* context_ = "reply";
};

class TraciWriter {
 public:
  void u8(std::uint8_t v) { buf_.push_back(v); }
  void i32(std::int32_t v);
  void f64(double v);
  void string(std::string_view s);
  void string_list(const std::vector<std::string>& list);

  // Opens a command `[len][id]`; end_command() patches the length, switching to the
  // extended form `[0][i32 len]` when the command exceeds 255 bytes.
  void begin_command(std::uint8_t id);
  void end_command();

  // Starts a message: reserves the 4-byte total length; finish() fills it.
  void begin_message();
  const std::vector<std::uint8_t>& finish();

  std::vector<std::uint8_t>& bytes() { return buf_; }

 private:
  std::vector<std::uint8_t> buf_;
  std::size_t command_start_ = 0;
};

}  // namespace coopsim::sim_bridge::traci
