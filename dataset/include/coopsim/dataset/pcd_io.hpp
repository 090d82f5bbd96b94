#pragma once
// coopsim's own PCD codec for dataset clouds (PCL-compatible, checked against PCL's
// reader and writer in tests/dataset).
//
// Written: PCD v0.7, DATA binary, fields x y z intensity (F 4), rgb (F 4, packed
// 0x00RRGGBB), label (U 1), instance (I 4), ring (U 2), packed (27 bytes per point),
// WIDTH = POINTS, HEIGHT 1. rgb is a grey copy of intensity for Open3D's legacy reader,
// which reads only x y z, normals and rgb: r = g = b = round(intensity * 255), so
// OpenCOOD's `np.asarray(pcd.colors)[:, 0]` is intensity to within 0.5/255 (the
// colour saturates at 0 and 255 outside [0, 1]; the intensity field keeps the value).
// Read: DATA ascii or binary, any field order, sizes 1/2/4/8, types F/U/I, COUNT >= 1
// (extra elements and unknown fields are skipped); x, y, z are required, the others
// default to 0 / kNone / kNoInstance / 0. intensity comes from the intensity field
// exactly; a file without one but with an rgb or rgba field of SIZE 4 (OPV2V's own
// files, written by Open3D) gets intensity = red / 255, as OpenCOOD reads it.
// binary_compressed is rejected with an Error. The header is checked against the file
// before anything is allocated: POINTS must fit in the bytes after the header (binary:
// a point's packed size each, ascii: two bytes per value at least) and WIDTH x HEIGHT
// must equal POINTS, so a forged header is an Error, never a huge allocation.
// Every error names the file.
#include <string>

#include "coopsim/common/point_cloud.hpp"

namespace coopsim::dataset {

void write_pcd(const std::string& path, const PointCloud& cloud);
PointCloud read_pcd(const std::string& path);

}  // namespace coopsim::dataset
