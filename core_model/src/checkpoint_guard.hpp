#pragma once
// Checks a checkpoint's zip container before libtorch opens it. torch's reader trusts
// the archive: record sizes size its buffers, and a TorchScript archive may carry code
// (`code/**.py`) that the loader compiles, and a `__setstate__` it runs while loading.
// coopsim's checkpoints are written by OutputArchive from modules with attributes only:
// stored (uncompressed) records inside the file, and class bodies without any `def`.
// Anything else is refused here with one line naming the file and the record, so a
// forged or foreign file can neither run code nor allocate beyond its own size.
#include <string>

namespace coopsim::core_model {

// Throws coopsim::Error naming `path` (and the record) when the file is not a zip this
// project writes: no end-of-central-directory, zip64 or a multi-disk archive, a record
// compressed or reaching past the central directory, names outside one top folder or
// with "..", or a code record that defines a method.
void check_checkpoint_container(const std::string& path);

}  // namespace coopsim::core_model
