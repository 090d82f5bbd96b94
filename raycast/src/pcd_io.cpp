// The only translation unit that includes PCL (compile cost, Eigen alignment).
#define PCL_NO_PRECOMPILE
#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <set>

#include "coopsim/common/error.hpp"
#include "coopsim/raycast/cloud_io.hpp"

namespace coopsim_pcd {
// The on-disk point: PCL's padded xyz plus our per-point attributes.
struct EIGEN_ALIGN16 LidarPoint {
  PCL_ADD_POINT4D;
  float intensity;
  std::uint8_t label;
  std::int32_t instance;
  std::uint16_t ring;
  PCL_MAKE_ALIGNED_OPERATOR_NEW
};
}  // namespace coopsim_pcd

POINT_CLOUD_REGISTER_POINT_STRUCT(coopsim_pcd::LidarPoint,
                                  (float, x, x)(float, y, y)(float, z, z)(float, intensity,
                                                                          intensity)(std::uint8_t,
                                                                                     label, label)(
                                      std::int32_t, instance, instance)(std::uint16_t, ring, ring))

namespace coopsim::raycast {

void save_pcd(const std::string& path, const PointCloud& cloud) {
  pcl::PointCloud<coopsim_pcd::LidarPoint> pc;
  pc.resize(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    auto& p = pc[i];
    p.x = cloud.x[i], p.y = cloud.y[i], p.z = cloud.z[i];
    p.intensity = cloud.intensity[i];
    p.label = cloud.label[i];
    p.instance = cloud.instance[i];
    p.ring = cloud.ring[i];
  }
  pc.width = static_cast<std::uint32_t>(cloud.size());
  pc.height = 1;
  pc.is_dense = true;
  int rc = -1;
  try {
    rc = pcl::io::savePCDFileBinary(path, pc);
  } catch (const std::exception& e) {
    throw Error(path, std::string("cannot write PCD: ") + e.what());
  }
  if (rc != 0) throw Error(path, "cannot write PCD");
}

PointCloud load_pcd(const std::string& path) {
  pcl::PCDReader reader;
  pcl::PCLPointCloud2 header;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0, data_type = 0;
  unsigned int data_idx = 0;
  if (reader.readHeader(path, header, origin, orientation, version, data_type, data_idx) != 0) {
    throw Error(path, "cannot read PCD header");
  }
  std::set<std::string> fields;
  for (const auto& f : header.fields) fields.insert(f.name);
  for (const char* need : {"x", "y", "z", "intensity", "label", "instance", "ring"}) {
    if (!fields.count(need)) throw Error(path, std::string("PCD lacks field '") + need + "'");
  }
  pcl::PointCloud<coopsim_pcd::LidarPoint> pc;
  if (reader.read(path, pc) != 0) throw Error(path, "cannot read PCD data");
  PointCloud out;
  out.reserve(pc.size());
  for (const auto& p : pc) {
    out.push_back(p.x, p.y, p.z, p.intensity, static_cast<SemanticLabel>(p.label), p.instance,
                  p.ring);
  }
  return out;
}

}  // namespace coopsim::raycast
