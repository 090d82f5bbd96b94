#pragma once
// Readers that read a whole file into memory (YAML configs, SUMO's XML, checkpoints)
// check its size against a stated cap first, so a huge or forged input is one line
// naming the file and the cap, never an allocation that takes the machine's memory or
// a bare std::bad_alloc. Each reader states its cap in its own header, far above any
// real input of its kind.
#include <cstdint>
#include <string>

namespace coopsim {

inline constexpr std::uintmax_t kMiB = std::uintmax_t(1) << 20;

// Throws coopsim::Error naming `path` when it is not a regular file or is larger than
// `max_bytes`; `what` names the kind of file in the message ("YAML file").
void check_file_size(const std::string& path, std::uintmax_t max_bytes, const char* what);

// std::filesystem::exists without its exception: a name the OS refuses (too long, a
// component that is a file) is "not there", never a filesystem_error past the one error
// type (found by fuzz.scenario_manifest with a 300-byte sumocfg name).
bool path_exists(const std::string& path);

// "16 MiB" for a whole number of MiB, else the bytes.
std::string size_text(std::uintmax_t bytes);

}  // namespace coopsim
