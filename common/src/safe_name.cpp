#include "coopsim/common/safe_name.hpp"

#include <cstdio>

#include "coopsim/common/stable_hash.hpp"

namespace coopsim {

namespace {

bool portable_char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' ||
         c == '_' || c == '-';
}

}  // namespace

std::string safe_file_component(std::string_view id) {
  std::string s(id.substr(0, kMaxSafeIdChars));
  bool changed = id.size() > kMaxSafeIdChars || id.empty();
  for (char& c : s) {
    if (!portable_char(c)) {
      c = '_';
      changed = true;
    }
  }
  // "." and ".." name folders, not files.
  if (s.find_first_not_of('.') == std::string::npos) {
    s.assign(s.empty() ? 1 : s.size(), '_');
    changed = true;
  }
  if (!changed) return s;
  char suffix[16];
  std::snprintf(suffix, sizeof suffix, "-%08x",
                static_cast<unsigned>(fnv1a(kFnv1aOffset, id.data(), id.size()) & 0xffffffffu));
  return s + suffix;
}

std::string printable_text(std::string_view text, std::size_t max_chars) {
  const std::string_view kept = text.substr(0, max_chars);
  std::string out;
  out.reserve(kept.size() + 3);
  for (const char ch : kept) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '\\') {
      out += "\\\\";
    } else if (c >= 0x20 && c < 0x7f) {
      out += ch;
    } else {
      char esc[8];
      std::snprintf(esc, sizeof esc, "\\x%02x", c);
      out += esc;
    }
  }
  if (text.size() > max_chars) out += "...";
  return out;
}

}  // namespace coopsim
