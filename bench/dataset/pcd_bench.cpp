// One 64 x 2048 lidar sweep (131072 points, 27 bytes each) written and read by the own
// PCD codec and by PCL (PCLPointCloud2, binary), in the same run so the ratio holds.
#include <benchmark/benchmark.h>
#include <pcl/io/pcd_io.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>

#include "coopsim/dataset/pcd_io.hpp"

using namespace coopsim;

namespace {

const std::string& tmp_path() {
  static const std::string p = (std::filesystem::temp_directory_path() /
                                ("coopsim_pcd_bench_" + std::to_string(::getpid()) + ".pcd"))
                                   .string();
  return p;
}

PointCloud sweep() {
  PointCloud c;
  c.reserve(64 * 2048);
  for (int ring = 0; ring < 64; ++ring) {
    for (int a = 0; a < 2048; ++a) {
      const float r = 5.0f + 0.01f * a;
      c.push_back(r * std::cos(a * 0.003f), r * std::sin(a * 0.003f), -1.9f + 0.03f * ring, 0.5f,
                  SemanticLabel::kRoad, a % 7 ? kNoInstance : a, static_cast<std::uint16_t>(ring));
    }
  }
  return c;
}

pcl::PCLPointCloud2 to_pcl(const PointCloud& c) {
  pcl::PCLPointCloud2 pc;
  const std::pair<const char*, std::uint8_t> fields[] = {
      {"x", pcl::PCLPointField::FLOAT32},   {"y", pcl::PCLPointField::FLOAT32},
      {"z", pcl::PCLPointField::FLOAT32},   {"intensity", pcl::PCLPointField::FLOAT32},
      {"label", pcl::PCLPointField::UINT8}, {"instance", pcl::PCLPointField::INT32},
      {"ring", pcl::PCLPointField::UINT16}};
  const std::uint32_t sizes[] = {4, 4, 4, 4, 1, 4, 2};
  std::uint32_t offset = 0;
  for (int k = 0; k < 7; ++k) {
    pcl::PCLPointField f;
    f.name = fields[k].first;
    f.offset = offset;
    f.datatype = fields[k].second;
    f.count = 1;
    pc.fields.push_back(f);
    offset += sizes[k];
  }
  pc.point_step = offset;
  pc.width = static_cast<std::uint32_t>(c.size());
  pc.height = 1;
  pc.row_step = pc.point_step * pc.width;
  pc.is_dense = true;
  pc.data.resize(pc.row_step);
  for (std::size_t i = 0; i < c.size(); ++i) {
    std::uint8_t* p = &pc.data[i * pc.point_step];
    std::memcpy(p, &c.x[i], 4);
    std::memcpy(p + 4, &c.y[i], 4);
    std::memcpy(p + 8, &c.z[i], 4);
    std::memcpy(p + 12, &c.intensity[i], 4);
    std::memcpy(p + 16, &c.label[i], 1);
    std::memcpy(p + 17, &c.instance[i], 4);
    std::memcpy(p + 21, &c.ring[i], 2);
  }
  return pc;
}

void BM_WriteOwn(benchmark::State& state) {
  const PointCloud c = sweep();
  for (auto _ : state) dataset::write_pcd(tmp_path(), c);
  state.SetItemsProcessed(state.iterations() * c.size());
}

void BM_WritePcl(benchmark::State& state) {
  const PointCloud c = sweep();
  for (auto _ : state) {
    // The conversion is part of what a PCL-based writer has to do.
    const pcl::PCLPointCloud2 pc = to_pcl(c);
    pcl::PCDWriter().writeBinary(tmp_path(), pc);
  }
  state.SetItemsProcessed(state.iterations() * c.size());
}

void BM_ReadOwn(benchmark::State& state) {
  const PointCloud c = sweep();
  dataset::write_pcd(tmp_path(), c);
  for (auto _ : state) benchmark::DoNotOptimize(dataset::read_pcd(tmp_path()));
  state.SetItemsProcessed(state.iterations() * c.size());
}

void BM_ReadPcl(benchmark::State& state) {
  const PointCloud c = sweep();
  dataset::write_pcd(tmp_path(), c);
  for (auto _ : state) {
    pcl::PCLPointCloud2 pc;
    pcl::io::loadPCDFile(tmp_path(), pc);  // raw blob only, no SoA conversion
    benchmark::DoNotOptimize(pc.data.data());
  }
  state.SetItemsProcessed(state.iterations() * c.size());
}

}  // namespace

BENCHMARK(BM_WriteOwn)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WritePcl)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadOwn)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadPcl)->Unit(benchmark::kMillisecond);
