#pragma once
// Private: Cyclone's log sink while security is in use (dds_security.cpp). Installed by
// the first secured Participant, so a plain process keeps Cyclone's own sink.
#include <string>

namespace coopsim::comm::detail {

// Counts and logs Cyclone's warnings about refused remote peers (security_rejections())
// and keeps its error texts for the next take_security_errors(); other messages are
// printed to stderr as Cyclone's default sink does.
void install_security_log_sink();

// While on, Cyclone's errors are kept for take_security_errors() instead of printed.
void capture_security_errors(bool on);

// Cyclone's error texts captured since capture_security_errors(true), which it ends ("; "-joined,
// at most 4 KB): why a secured participant or writer could not be created.
std::string take_security_errors();

}  // namespace coopsim::comm::detail
