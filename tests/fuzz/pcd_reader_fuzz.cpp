// libFuzzer target: dataset's PCD reader (read_pcd) on any file contents.
//
// The reader takes a path (it sizes its checks by the file's size), so each input is
// written to a scratch file first. Beyond "a cloud or a coopsim::Error", a cloud it
// returns must be consistent: every array as long as the cloud, and no more points
// than the file's bytes can hold (a forged POINTS must never size the arrays).
#include "coopsim/dataset/pcd_io.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace coopsim;
  if (size > fuzz::kMaxInputBytes) return -1;
  static const fuzz::ScratchFile file("cloud.pcd");
  file.write(data, size);
  fuzz::expect_ok_or_error([&] {
    const PointCloud c = dataset::read_pcd(file.path());
    const std::size_t n = c.size();
    if (c.y.size() != n || c.z.size() != n || c.intensity.size() != n || c.label.size() != n ||
        c.instance.size() != n || c.ring.size() != n || n > size)
      std::abort();
  });
  return 0;
}
