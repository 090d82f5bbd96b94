#pragma once
// PCL as the reference reader of the PCDs the product writes (header-only: only the
// suites that link PCL include it).
#include <gtest/gtest.h>
#include <pcl/PCLPointCloud2.h>

#include <cstring>
#include <string>

namespace coopsim::test_support {

// Field `name` of point `point` of a cloud PCL loaded, or a test failure if absent.
template <class T>
T pcl_field(const pcl::PCLPointCloud2& pc, const std::string& name, std::size_t point) {
  for (const auto& f : pc.fields) {
    if (f.name != name) continue;
    T v;
    std::memcpy(&v, &pc.data[point * pc.point_step + f.offset], sizeof(T));
    return v;
  }
  ADD_FAILURE() << "no field " << name;
  return T{};
}

}  // namespace coopsim::test_support
