#pragma once
// Write-to-temporary-then-rename, the one primitive behind resumable datasets, checkpoints,
// eval.json and PNGs: a reader never sees a half-written file under its final name.
#include <cstddef>
#include <string>

namespace coopsim {

// Writes `bytes` to a temporary next to `path` (its name carries the process id, so two
// processes writing the same file never share one) and renames it to `path`.
void write_file_atomic(const std::string& path, const void* data, std::size_t size);
inline void write_file_atomic(const std::string& path, const std::string& bytes) {
  write_file_atomic(path, bytes.data(), bytes.size());
}
// Renames `tmp` to `path`, naming both in the Error.
void rename_into_place(const std::string& tmp, const std::string& path);
std::string read_text_file(const std::string& path);

}  // namespace coopsim
