#pragma once
// The wall-clock time stamps stored with runs and benchmark nights: UTC, ISO 8601, to the
// second ("2026-12-17T17:02:05Z"), so they sort as text and mean the same on every host.
#include <string>

namespace coopsim {

std::string utc_now_iso8601();

}  // namespace coopsim
