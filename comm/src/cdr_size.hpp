#pragma once
// Private: counts the XCDR1 size of a sample field by field (what Cyclone puts on the
// wire for these `final` types), so byte budgets and size limits use real wire bytes.
#include <cstddef>
#include <string>

namespace coopsim::comm::detail {

class CdrSize {
 public:
  CdrSize() : n_(4) {}  // encapsulation header
  // One primitive of `size` bytes, aligned to its size (relative to the payload start).
  CdrSize& prim(size_t size, size_t count = 1) {
    if (count == 0) return *this;
    align(size);
    n_ += size * count;
    return *this;
  }
  CdrSize& str(const std::string& s) { return prim(4).prim(1, s.size() + 1); }
  CdrSize& seq(size_t elem_size, size_t count) { return prim(4).prim(elem_size, count); }
  CdrSize& pose() { return prim(8, 5); }
  CdrSize& box() { return prim(4, 8); }
  // The payload is padded to a multiple of 4 (the encapsulation options say by how
  // much), as Cyclone's serializer does.
  size_t bytes() const { return 4 + (n_ - 4 + 3) / 4 * 4; }

 private:
  void align(size_t a) {
    const size_t pos = n_ - 4;
    n_ += (a - pos % a) % a;
  }
  size_t n_;
};

}  // namespace coopsim::comm::detail
