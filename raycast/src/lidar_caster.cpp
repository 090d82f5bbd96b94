#include "coopsim/raycast/lidar_caster.hpp"

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <string>

#include "coopsim/common/error.hpp"
#include "lidar_scene_impl.hpp"
#include "noise.hpp"
#include "packet_compaction.hpp"
#include "rotation.hpp"

namespace coopsim::raycast {

// Everything derived from the config once: direction tables (padded to whole
// packets so the hot loop needs no bounds checks), the scaled Gaussian table and the
// drop threshold on the upper 32 hash bits.
struct LidarCaster::Tables {
  LidarConfig config;
  std::vector<float> cos_el, sin_el, cos_az, sin_az, gauss;
  std::uint64_t drop_threshold = 0;  // drop when (hash >> 32) < threshold
  int packets_per_ring = 0;
  std::size_t slot = 0;             // output slot per ring: whole packets, so padded lanes fit
  CpuIsa path = CpuIsa::kPortable;  // which per-packet pass cast() runs
};

namespace {

// A sensor pose for one sweep: origin and rotation in the world, and the ego box in
// the sensor frame (axis-aligned there, since the sensor shares the ego's rotation).
struct SensorFrame {
  float org[3];
  float rot[9];
  float box_min[3], box_max[3];
  bool mask = false;
};

SensorFrame make_frame(const LidarConfig& c, const SensorRequest& s) {
  SensorFrame f;
  const VehicleBox& b = s.ego;
  const Pose sensor = sensor_pose(b, c);
  const auto r = pose_rotation(sensor);
  const double m[3] = {c.mount_x_m, c.mount_y_m, c.mount_z_m};
  f.org[0] = static_cast<float>(sensor.x_m);
  f.org[1] = static_cast<float>(sensor.y_m);
  f.org[2] = static_cast<float>(sensor.z_m);
  for (int i = 0; i < 9; ++i) f.rot[i] = static_cast<float>(r[i]);
  const double half[3] = {0.5 * b.length_m, 0.5 * b.width_m, 0.0};
  const double lo[3] = {-half[0], -half[1], 0.0}, hi[3] = {half[0], half[1], b.height_m};
  for (int i = 0; i < 3; ++i) {
    f.box_min[i] = static_cast<float>(lo[i] - m[i]);
    f.box_max[i] = static_cast<float>(hi[i] - m[i]);
  }
  f.mask = b.length_m > 0.0 && b.width_m > 0.0 && b.height_m > 0.0;
  return f;
}

// Distance at which a ray from the sensor origin along unit `d` (sensor frame) has
// left the ego box, or 0 when it never enters it.
inline float self_mask_tnear(const SensorFrame& f, const float d[3]) {
  float t_in = 0.0f, t_out = 1e30f;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0f) {
      if (f.box_min[i] > 0.0f || f.box_max[i] < 0.0f) return 0.0f;
      continue;
    }
    const float inv = 1.0f / d[i];
    float t0 = f.box_min[i] * inv, t1 = f.box_max[i] * inv;
    if (t0 > t1) std::swap(t0, t1);
    t_in = std::max(t_in, t0);
    t_out = std::min(t_out, t1);
  }
  return t_out >= t_in ? t_out + 1e-3f : 0.0f;  // a millimetre past the exit face
}

// Sets up the 16 rays of ring `ring`, columns [c0, c0 + 16).
inline void fill_packet(const LidarCaster::Tables& t, const SensorFrame& f, int ring, int c0,
                        RTCRayHit16& rh, int* valid) {
  const float ce = t.cos_el[static_cast<std::size_t>(ring)];
  const float se = t.sin_el[static_cast<std::size_t>(ring)];
  const int steps = t.config.azimuth_steps;
  const float tfar = static_cast<float>(t.config.range_max_m);
  for (int k = 0; k < kPacket; ++k) {
    const std::size_t c = static_cast<std::size_t>(c0 + k);
    const float d[3] = {ce * t.cos_az[c], ce * t.sin_az[c], se};
    valid[k] = c0 + k < steps ? -1 : 0;
    rh.ray.org_x[k] = f.org[0];
    rh.ray.org_y[k] = f.org[1];
    rh.ray.org_z[k] = f.org[2];
    rh.ray.dir_x[k] = f.rot[0] * d[0] + f.rot[1] * d[1] + f.rot[2] * d[2];
    rh.ray.dir_y[k] = f.rot[3] * d[0] + f.rot[4] * d[1] + f.rot[5] * d[2];
    rh.ray.dir_z[k] = f.rot[6] * d[0] + f.rot[7] * d[1] + f.rot[8] * d[2];
    rh.ray.tnear[k] = f.mask ? self_mask_tnear(f, d) : 0.0f;
    rh.ray.tfar[k] = tfar;
    rh.ray.time[k] = 0.0f;
    rh.ray.mask[k] = 0xFFFFFFFFu;
    rh.ray.id[k] = 0;
    rh.ray.flags[k] = 0;
    rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
  }
}

void resize_cloud(PointCloud& c, std::size_t n) {
  c.x.resize(n), c.y.resize(n), c.z.resize(n), c.intensity.resize(n);
  c.label.resize(n), c.instance.resize(n), c.ring.resize(n);
}

// Moves [src, src + n) to dst in every field (dst <= src: memmove semantics).
void move_block(PointCloud& c, std::size_t dst, std::size_t src, std::size_t n) {
  if (dst == src || n == 0) return;
  std::memmove(&c.x[dst], &c.x[src], n * sizeof(float));
  std::memmove(&c.y[dst], &c.y[src], n * sizeof(float));
  std::memmove(&c.z[dst], &c.z[src], n * sizeof(float));
  std::memmove(&c.intensity[dst], &c.intensity[src], n * sizeof(float));
  std::memmove(&c.label[dst], &c.label[src], n * sizeof(std::uint8_t));
  std::memmove(&c.instance[dst], &c.instance[src], n * sizeof(std::int32_t));
  std::memmove(&c.ring[dst], &c.ring[src], n * sizeof(std::uint16_t));
}

RTCIntersectContext coherent_context() {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  return ctx;
}

}  // namespace

Pose sensor_pose(const VehicleBox& vehicle, const LidarConfig& lidar) {
  Pose p = vehicle.pose;
  const double c = std::cos(p.yaw_rad), s = std::sin(p.yaw_rad);
  p.x_m += c * lidar.mount_x_m - s * lidar.mount_y_m;
  p.y_m += s * lidar.mount_x_m + c * lidar.mount_y_m;
  p.z_m += lidar.mount_z_m;
  p.pitch_rad = 0.0;
  p.roll_rad = 0.0;
  return p;
}

std::uint64_t sweep_seed(std::uint64_t run_seed, std::int64_t sensor_id, std::int64_t step) {
  return mix64(mix64(mix64(run_seed) + static_cast<std::uint64_t>(sensor_id)) +
               static_cast<std::uint64_t>(step));
}

LidarCaster::LidarCaster(LidarConfig config, std::optional<CpuIsa> path)
    : tables_(std::make_unique<Tables>()) {
  config.validate();
  Tables& t = *tables_;
  t.config = std::move(config);
  const LidarConfig& c = t.config;
  t.packets_per_ring = (c.azimuth_steps + kPacket - 1) / kPacket;
  t.slot = static_cast<std::size_t>(t.packets_per_ring) * kPacket;
  for (double e : c.elevations_deg) {
    t.cos_el.push_back(static_cast<float>(std::cos(deg_to_rad(e))));
    t.sin_el.push_back(static_cast<float>(std::sin(deg_to_rad(e))));
  }
  const std::size_t padded = static_cast<std::size_t>(t.packets_per_ring) * kPacket;
  t.cos_az.assign(padded, 1.0f);
  t.sin_az.assign(padded, 0.0f);
  for (int i = 0; i < c.azimuth_steps; ++i) {
    const double a = 2.0 * kPi * i / c.azimuth_steps;
    t.cos_az[static_cast<std::size_t>(i)] = static_cast<float>(std::cos(a));
    t.sin_az[static_cast<std::size_t>(i)] = static_cast<float>(std::sin(a));
  }
  t.gauss = gaussian_table(c.range_noise_sigma_m);
  t.path = path.value_or(cpu_isa_in_use());
  if (!cpu_has_isa(t.path)) {
    throw Error("lidar caster", std::string("this CPU has no ") + cpu_isa_name(t.path) +
                                    " (best: " + cpu_isa_name(cpu_isa_detected()) + ")");
  }
  t.drop_threshold = static_cast<std::uint64_t>(std::llround(c.drop_probability * 4294967296.0));
}

LidarCaster::~LidarCaster() = default;
LidarCaster::LidarCaster(LidarCaster&&) noexcept = default;
LidarCaster& LidarCaster::operator=(LidarCaster&&) noexcept = default;

const LidarConfig& LidarCaster::config() const {
  return tables_->config;
}

CpuIsa LidarCaster::path() const {
  return tables_->path;
}

namespace {

// Casts rings [ring_begin, ring_end) of one sensor and writes the returns compacted
// from index `first` (= ring_begin * slot) of `out`; returns the number of points
// written. Instantiated three times, for baseline x86-64, x86-64-v3 (AVX2, FMA) and
// AVX-512 (the tree is built for baseline x86-64; cpu_isa.hpp picks at run time).
// The file is compiled with -ffp-contract=off, so no variant fuses a multiply and an
// add that another keeps apart: the three give the same bits.
template <class Compaction>
inline __attribute__((always_inline)) std::size_t cast_rings_body(
    const LidarCaster::Tables& t, const LidarScene::Impl& s, const SensorFrame& f,
    std::uint64_t seed, int ring_begin, int ring_end, PointCloud& out, std::size_t first,
    const Compaction& compact) {
  RTCIntersectContext ctx = coherent_context();
  alignas(64) RTCRayHit16 rh;
  alignas(64) int valid[kPacket];
  PacketLanes lanes;
  const std::size_t steps = static_cast<std::size_t>(t.config.azimuth_steps);
  const float decay = static_cast<float>(t.config.intensity_decay_per_m);
  const std::uint32_t gauss_mask = (1u << kGaussBits) - 1;
  // Raw pointers and hoisted tables: the uint8 label store may alias anything, which
  // would make the compiler reload every vector's data pointer after it.
  const OutPtrs o{out.x.data(),     out.y.data(),        out.z.data(),   out.intensity.data(),
                  out.label.data(), out.instance.data(), out.ring.data()};
  const float* const gauss = t.gauss.data();
  const float* const cos_az = t.cos_az.data();
  const float* const sin_az = t.sin_az.data();
  const std::uint64_t drop_threshold = t.drop_threshold;
  const unsigned static_inst = s.static_inst_id;
  const std::uint8_t* const* const labels = s.label_ptr.data();
  const std::int32_t* const instance_of_geom = s.instance_of_geom.data();
  std::size_t n = first;
  for (int ring = ring_begin; ring < ring_end; ++ring) {
    const std::size_t ray0 = static_cast<std::size_t>(ring) * steps;
    const float ce = t.cos_el[static_cast<std::size_t>(ring)];
    const float se = t.sin_el[static_cast<std::size_t>(ring)];
    for (int p = 0; p < t.packets_per_ring; ++p) {
      const int c0 = p * kPacket;
      fill_packet(t, f, ring, c0, rh, valid);
      rtcIntersect16(valid, s.top_scene, &ctx, &rh);
      // Pass 1, branch-free over the 16 lanes: keep flag, noisy range, label, id.
      for (int k = 0; k < kPacket; ++k) {
        const std::uint64_t h = ray_hash(seed, ray0 + static_cast<std::size_t>(c0 + k));
        // A padding lane (past the ring's last azimuth) is never a point. Its geomID is
        // not to be trusted: with a non-AVX-512 ISA Embree splits the 16-wide packet
        // and may trace (and write) the inactive lanes too.
        const bool hit = valid[k] != 0 && rh.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID;
        lanes.keep[k] = hit & ((h >> 32) >= drop_threshold);
        lanes.range_m[k] = rh.ray.tfar[k] + gauss[h & gauss_mask];
        const unsigned inst = rh.hit.instID[0][k];
        const bool is_static = inst == static_inst;
        lanes.label[k] = !hit        ? 0
                         : is_static ? labels[rh.hit.geomID[k]][rh.hit.primID[k]]
                                     : static_cast<std::int32_t>(SemanticLabel::kVehicle);
        lanes.instance[k] = !hit || is_static ? kNoInstance : instance_of_geom[inst];
      }
      n = compact(lanes, ce, se, decay, cos_az + c0, sin_az + c0, static_cast<std::uint16_t>(ring),
                  o, n);
    }
  }
  return n - first;
}

std::size_t cast_rings_portable(const LidarCaster::Tables& t, const LidarScene::Impl& s,
                                const SensorFrame& f, std::uint64_t seed, int ring_begin,
                                int ring_end, PointCloud& out, std::size_t first) {
  return cast_rings_body(t, s, f, seed, ring_begin, ring_end, out, first, ScalarCompaction{});
}

__attribute__((target("arch=x86-64-v3"))) std::size_t cast_rings_avx2(
    const LidarCaster::Tables& t, const LidarScene::Impl& s, const SensorFrame& f,
    std::uint64_t seed, int ring_begin, int ring_end, PointCloud& out, std::size_t first) {
  return cast_rings_body(t, s, f, seed, ring_begin, ring_end, out, first, ScalarCompaction{});
}

__attribute__((target("avx512f,avx512bw,avx512dq,avx512vl,avx2,fma,bmi2"))) std::size_t
cast_rings_avx512(const LidarCaster::Tables& t, const LidarScene::Impl& s, const SensorFrame& f,
                  std::uint64_t seed, int ring_begin, int ring_end, PointCloud& out,
                  std::size_t first) {
  return cast_rings_body(t, s, f, seed, ring_begin, ring_end, out, first, Avx512Compaction{});
}

std::size_t cast_rings(const LidarCaster::Tables& t, const LidarScene::Impl& s,
                       const SensorFrame& f, std::uint64_t seed, int ring_begin, int ring_end,
                       PointCloud& out, std::size_t first) {
  switch (t.path) {
    case CpuIsa::kAvx512:
      return cast_rings_avx512(t, s, f, seed, ring_begin, ring_end, out, first);
    case CpuIsa::kAvx2:
      return cast_rings_avx2(t, s, f, seed, ring_begin, ring_end, out, first);
    case CpuIsa::kPortable:
      break;
  }
  return cast_rings_portable(t, s, f, seed, ring_begin, ring_end, out, first);
}

// Ring chunks per sensor: one (no compaction copy at all) when a single thread runs
// or when there are enough sensors to keep every thread busy; more otherwise.
int chunks_per_sensor(std::size_t sensors, int rings) {
  const std::size_t threads = std::min<std::size_t>(
      tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism),
      static_cast<std::size_t>(tbb::this_task_arena::max_concurrency()));
  if (threads <= 1 || sensors == 0) return 1;
  const std::size_t want = (8 * threads + sensors - 1) / sensors;
  return static_cast<int>(std::min<std::size_t>(want, static_cast<std::size_t>(rings)));
}

}  // namespace

void LidarCaster::cast(const LidarScene& scene, const std::vector<SensorRequest>& sensors,
                       std::vector<PointCloud>& clouds) const {
  const Tables& t = *tables_;
  const LidarScene::Impl& s = scene.impl();
  const int rings = t.config.channels();
  const std::size_t per_sweep = static_cast<std::size_t>(rings) * t.slot;
  clouds.resize(sensors.size());
  std::vector<SensorFrame> frames(sensors.size());
  for (std::size_t i = 0; i < sensors.size(); ++i) {
    frames[i] = make_frame(t.config, sensors[i]);
    resize_cloud(clouds[i], per_sweep);  // room for every ray; shrunk at the end
  }
  const int chunks = chunks_per_sensor(sensors.size(), rings);
  const auto ring_of_chunk = [&](int c) { return c * rings / chunks; };
  std::vector<std::uint32_t> counts(sensors.size() * static_cast<std::size_t>(chunks), 0);

  tbb::parallel_for(std::size_t{0}, counts.size(), [&](std::size_t task) {
    const std::size_t sensor = task / static_cast<std::size_t>(chunks);
    const int chunk = static_cast<int>(task % static_cast<std::size_t>(chunks));
    const int r0 = ring_of_chunk(chunk), r1 = ring_of_chunk(chunk + 1);
    counts[task] = static_cast<std::uint32_t>(cast_rings(t, s, frames[sensor], sensors[sensor].seed,
                                                         r0, r1, clouds[sensor],
                                                         static_cast<std::size_t>(r0) * t.slot));
  });

  // Compact: chunk blocks slide down over the unused tail of the previous ones.
  tbb::parallel_for(std::size_t{0}, sensors.size(), [&](std::size_t sensor) {
    PointCloud& out = clouds[sensor];
    std::size_t dst = 0;
    for (int c = 0; c < chunks; ++c) {
      const std::size_t n =
          counts[sensor * static_cast<std::size_t>(chunks) + static_cast<std::size_t>(c)];
      move_block(out, dst, static_cast<std::size_t>(ring_of_chunk(c)) * t.slot, n);
      dst += n;
    }
    resize_cloud(out, dst);
  });
  s.device.check("lidar cast");
}

std::uint64_t LidarCaster::cast_bare(const LidarScene& scene,
                                     const std::vector<SensorRequest>& sensors) const {
  const Tables& t = *tables_;
  const LidarScene::Impl& s = scene.impl();
  const int rings = t.config.channels();
  std::vector<SensorFrame> frames(sensors.size());
  for (std::size_t i = 0; i < sensors.size(); ++i) frames[i] = make_frame(t.config, sensors[i]);
  std::atomic<std::uint64_t> hits{0};
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, sensors.size() * static_cast<std::size_t>(rings)),
      [&](const auto& range) {
        RTCIntersectContext ctx = coherent_context();
        alignas(64) RTCRayHit16 rh;
        alignas(64) int valid[kPacket];
        std::uint64_t local = 0;
        for (std::size_t task = range.begin(); task != range.end(); ++task) {
          const SensorFrame& f = frames[task / static_cast<std::size_t>(rings)];
          const int ring = static_cast<int>(task % static_cast<std::size_t>(rings));
          for (int p = 0; p < t.packets_per_ring; ++p) {
            fill_packet(t, f, ring, p * kPacket, rh, valid);
            rtcIntersect16(valid, s.top_scene, &ctx, &rh);
            for (int k = 0; k < kPacket; ++k)
              local += valid[k] != 0 && rh.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID;
          }
        }
        hits += local;
      });
  s.device.check("lidar cast (bare)");
  return hits.load();
}

}  // namespace coopsim::raycast
