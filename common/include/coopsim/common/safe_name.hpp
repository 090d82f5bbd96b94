#pragma once
// Names from outside (SUMO vehicle and polygon ids: any string a route or poly file
// holds; DDS sender ids, scenario and method strings: anything a peer on the domain
// sends) made safe where they become a file name or a log line.
//
// Every file named after a vehicle goes through safe_file_component, so an id such as
// "../../x" or "cav/0" never leaves the output folder or makes a subfolder. Every log
// line or error message that quotes such a name goes through printable_text, so an id
// holding a newline cannot forge a second log line, nor a terminal escape recolour or
// erase the user's terminal.
#include <cstddef>
#include <string>
#include <string_view>

namespace coopsim {

inline constexpr std::size_t kMaxSafeIdChars = 100;  // file names stay far below 255 bytes

// `id` itself when it is 1..kMaxSafeIdChars characters of [A-Za-z0-9._-] and not only
// dots; otherwise every other character becomes '_', dots-only becomes underscores, the
// result is cut to kMaxSafeIdChars, and "-" + 8 hex digits of the id's FNV-1a hash are
// appended, so two ids that map to the same characters still get different names.
std::string safe_file_component(std::string_view id);

inline constexpr std::size_t kMaxPrintableChars = 100;

// `text` for a log line: every byte outside printable ASCII (controls, DEL, and the bytes
// of UTF-8 sequences, which a terminal may also interpret) becomes "\xNN", a backslash
// becomes "\\" (so the escaping cannot be forged either), and text longer than
// `max_chars` input bytes is cut there with "..." appended. Printable ids are unchanged.
std::string printable_text(std::string_view text, std::size_t max_chars = kMaxPrintableChars);

}  // namespace coopsim
