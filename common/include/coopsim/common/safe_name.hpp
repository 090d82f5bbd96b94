#pragma once
// Ids from outside (SUMO vehicle ids: any string a route file holds) as one path
// component. Every file named after a vehicle goes through safe_file_component, so an
// id such as "../../x" or "cav/0" never leaves the output folder or makes a subfolder.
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

}  // namespace coopsim
