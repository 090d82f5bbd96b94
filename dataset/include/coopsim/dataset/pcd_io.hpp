#pragma once
// coopsim's own PCD codec for dataset clouds (PCL-compatible, checked against PCL's
// reader and writer in tests/dataset).
//
// Written: PCD v0.7, DATA binary, fields x y z intensity (F 4, as OPV2V), label (U 1),
// instance (I 4), ring (U 2), packed (23 bytes per point), WIDTH = POINTS, HEIGHT 1.
// Read: DATA ascii or binary, any field order, sizes 1/2/4/8, types F/U/I, COUNT >= 1
// (extra elements and unknown fields are skipped); x, y, z are required, the others
// default to 0 / kNone / kNoInstance / 0. binary_compressed is rejected with an Error.
// Every error names the file.
#include <string>

#include "coopsim/common/point_cloud.hpp"

namespace coopsim::dataset {

void write_pcd(const std::string& path, const PointCloud& cloud);
PointCloud read_pcd(const std::string& path);

}  // namespace coopsim::dataset
