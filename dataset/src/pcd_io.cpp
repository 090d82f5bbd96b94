#include "coopsim/dataset/pcd_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <type_traits>
#include <vector>

#include "coopsim/common/error.hpp"

namespace coopsim::dataset {

namespace {

// Open3D's colour of a point whose intensity is v: r = g = b = round(v * 255), v taken in
// [0, 1] (NaN -> 0), packed 0x00RRGGBB as PCL and Open3D pack `rgb`. double(v) * 255 is
// exact, so + 0.5 and truncation round as Open3D's own writer does (std::round).
std::uint32_t grey_rgb(float v) {
  const std::uint32_t q =
      v > 0.0f ? (v < 1.0f ? static_cast<std::uint32_t>(double{v} * 255.0 + 0.5) : 255u) : 0u;
  return q << 16 | q << 8 | q;
}

}  // namespace

void write_pcd(const std::string& path, const PointCloud& c) {
  const std::size_t n = c.size();
  if (c.y.size() != n || c.z.size() != n || c.intensity.size() != n || c.label.size() != n ||
      c.instance.size() != n || c.ring.size() != n) {
    throw Error(path, "point cloud arrays have different lengths");
  }
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw Error(path, "cannot open for writing");
  out << "# .PCD v0.7 - Point Cloud Data file format\n"
      << "VERSION 0.7\n"
      << "FIELDS x y z intensity rgb label instance ring\n"
      << "SIZE 4 4 4 4 4 1 4 2\n"
      << "TYPE F F F F F U I U\n"
      << "COUNT 1 1 1 1 1 1 1 1\n"
      << "WIDTH " << n << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\n"
      << "POINTS " << n << "\nDATA binary\n";
  constexpr std::size_t kStep = 27;
  std::vector<char> buf(n * kStep);
  for (std::size_t i = 0; i < n; ++i) {
    char* p = buf.data() + i * kStep;
    const std::uint32_t rgb = grey_rgb(c.intensity[i]);
    std::memcpy(p + 0, &c.x[i], 4);
    std::memcpy(p + 4, &c.y[i], 4);
    std::memcpy(p + 8, &c.z[i], 4);
    std::memcpy(p + 12, &c.intensity[i], 4);
    std::memcpy(p + 16, &rgb, 4);  // little-endian: bytes b, g, r, 0
    std::memcpy(p + 20, &c.label[i], 1);
    std::memcpy(p + 21, &c.instance[i], 4);
    std::memcpy(p + 25, &c.ring[i], 2);
  }
  out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
  if (!out) throw Error(path, "write failed (disk full?)");
}

namespace {

struct Field {
  std::string name;
  int size = 4;
  char type = 'F';
  int count = 1;
  std::size_t offset = 0;  // bytes into a binary point
};

double decode(const char* p, const Field& f) {
  if (f.type == 'F') {
    if (f.size == 4) {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
    double v;
    std::memcpy(&v, p, 8);
    return v;
  }
  if (f.type == 'U') {
    std::uint64_t v = 0;
    std::memcpy(&v, p, f.size);  // little-endian host, as PCD binary assumes
    return static_cast<double>(v);
  }
  switch (f.size) {
    case 1: {
      std::int8_t v;
      std::memcpy(&v, p, 1);
      return v;
    }
    case 2: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    case 4: {
      std::int32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    default: {
      std::int64_t v;
      std::memcpy(&v, p, 8);
      return static_cast<double>(v);
    }
  }
}

// The red byte of a packed 0x00RRGGBB colour from one ascii value: F holds the bits
// of a float (as PCL and Open3D write it), U and I the integer. A value no 4-byte
// field can hold is an Error.
std::uint8_t ascii_red(double value, const Field& f, const std::string& path) {
  std::uint32_t bits = 0;
  if (f.type == 'F' && std::abs(value) <= std::numeric_limits<float>::max()) {
    const auto v = static_cast<float>(value);
    std::memcpy(&bits, &v, 4);
  } else if (f.type != 'F' && value >= std::numeric_limits<std::int32_t>::lowest() &&
             value <= std::numeric_limits<std::uint32_t>::max()) {
    bits = static_cast<std::uint32_t>(static_cast<std::int64_t>(value));
  } else {
    throw Error(path, "field '" + f.name + "' value out of range");
  }
  return static_cast<std::uint8_t>(bits >> 16);
}

// The fewest bytes one ascii point can take: one character per value and one
// separator after it.
std::size_t min_ascii_point_bytes(const std::vector<Field>& fields) {
  std::size_t values = 0;
  for (const Field& f : fields) values += static_cast<std::size_t>(f.count);
  return 2 * values;
}

// A forged or corrupt header must not size the allocations: `points` is checked against
// what the bytes after the header can hold (point_bytes each; +1: the last ascii point
// needs no separator) before anything is allocated.
void check_points_fit(const std::string& path, std::ifstream& in, std::size_t points,
                      std::size_t point_bytes) {
  std::error_code ec;
  const std::uintmax_t file_bytes = std::filesystem::file_size(path, ec);
  const std::streamoff header_bytes = in.tellg();
  if (ec || header_bytes < 0) throw Error(path, "cannot tell the size of the point cloud file");
  const std::uintmax_t data_bytes = file_bytes - static_cast<std::uintmax_t>(header_bytes);
  if (point_bytes == 0 || points > (data_bytes + 1) / point_bytes)
    throw Error(path, "PCD header says " + std::to_string(points) + " points of at least " +
                          std::to_string(point_bytes) + " bytes but the file holds only " +
                          std::to_string(data_bytes) +
                          " bytes of data (truncated, or a corrupt header)");
}

}  // namespace

PointCloud read_pcd(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path, "cannot open point cloud");
  std::vector<Field> fields;
  std::size_t points = 0, width = 0, height = 1;
  bool have_points = false, have_width = false;
  std::string data, line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key == "FIELDS") {
      for (std::string name; ls >> name;) fields.push_back({name});
    } else if (key == "SIZE" || key == "TYPE" || key == "COUNT") {
      for (auto& f : fields) {
        if (key == "SIZE") ls >> f.size;
        if (key == "TYPE") ls >> f.type;
        if (key == "COUNT") ls >> f.count;
        if (!ls) throw Error(path, "PCD header line " + key + " has fewer entries than FIELDS");
      }
    } else if (key == "POINTS") {
      ls >> points;
      have_points = static_cast<bool>(ls);
    } else if (key == "WIDTH") {
      ls >> width;
      have_width = static_cast<bool>(ls);
    } else if (key == "HEIGHT") {
      ls >> height;
    } else if (key == "DATA") {
      ls >> data;
      break;
    }
  }
  if (data.empty()) throw Error(path, "not a PCD file (no DATA line)");
  if (!have_points) throw Error(path, "PCD header without POINTS");
  if (data != "binary" && data != "ascii")
    throw Error(path, "PCD DATA " + data + " not supported (binary or ascii only)");
  std::size_t step = 0;
  int ix = -1, iy = -1, iz = -1, ii = -1, il = -1, in_ = -1, ir = -1, irgb = -1;
  for (std::size_t k = 0; k < fields.size(); ++k) {
    Field& f = fields[k];
    const bool size_ok = f.size == 1 || f.size == 2 || f.size == 4 || f.size == 8;
    if (!size_ok || (f.type != 'F' && f.type != 'U' && f.type != 'I') || f.count < 1 ||
        (f.type == 'F' && f.size < 4)) {
      throw Error(path, "PCD field '" + f.name + "' has an unsupported SIZE/TYPE/COUNT");
    }
    f.offset = step;
    step += static_cast<std::size_t>(f.size) * f.count;
    const int ki = static_cast<int>(k);
    if (f.name == "x") ix = ki;
    if (f.name == "y") iy = ki;
    if (f.name == "z") iz = ki;
    if (f.name == "intensity") ii = ki;
    if (f.name == "label") il = ki;
    if (f.name == "instance") in_ = ki;
    if (f.name == "ring") ir = ki;
    if ((f.name == "rgb" || f.name == "rgba") && f.size == 4 && irgb < 0) irgb = ki;
  }
  // Without an intensity field (OPV2V's own files, written by Open3D), intensity is the
  // red channel / 255, as OpenCOOD reads it; with one, the colour is not read.
  if (ii >= 0) irgb = -1;
  if (ix < 0 || iy < 0 || iz < 0) throw Error(path, "PCD without x, y, z fields");
  if (points == 0) throw Error(path, "empty point cloud (POINTS 0)");
  // PCL's rule: the organised shape holds exactly the points (a product that wraps
  // around is no shape at all).
  if (have_width && (height == 0 || width > points / height || width * height != points))
    throw Error(path, "PCD header says WIDTH " + std::to_string(width) + " x HEIGHT " +
                          std::to_string(height) + " but POINTS " + std::to_string(points));
  check_points_fit(path, in, points, data == "binary" ? step : min_ascii_point_bytes(fields));

  PointCloud c;
  c.x.resize(points);
  c.y.resize(points);
  c.z.resize(points);
  c.intensity.assign(points, 0.0f);
  c.label.assign(points, static_cast<std::uint8_t>(SemanticLabel::kNone));
  c.instance.assign(points, kNoInstance);
  c.ring.assign(points, 0);
  // Stores one decoded value; integer targets reject values they cannot hold (a cast
  // would be undefined, a clamp would hide a foreign file's meaning).
  auto store = [&](auto& out, std::size_t i, double value, const Field& f) {
    using T = typename std::decay_t<decltype(out)>::value_type;
    if constexpr (std::is_integral_v<T>) {
      if (!(value >= static_cast<double>(std::numeric_limits<T>::lowest()) &&
            value <= static_cast<double>(std::numeric_limits<T>::max())))
        throw Error(path,
                    "field '" + f.name + "' value out of range at point " + std::to_string(i));
    }
    out[i] = static_cast<T>(value);
  };
  if (data == "binary") {
    // Chunks of ~64 KiB through one small buffer: a cloud-sized temporary costs more in
    // page faults than the decoding itself.
    const std::size_t chunk = std::max<std::size_t>(1, 65536 / std::max<std::size_t>(1, step));
    std::vector<char> blob(chunk * step);
    for (std::size_t first = 0; first < points; first += chunk) {
      const std::size_t n = std::min(chunk, points - first);
      in.read(blob.data(), static_cast<std::streamsize>(n * step));
      const auto got = static_cast<std::size_t>(in.gcount());
      if (got < n * step)
        throw Error(path, "truncated: " + std::to_string(first + got / step) + " of " +
                              std::to_string(points) + " points present");
      auto column = [&](int k, auto& out) {
        if (k < 0) return;
        const Field& f = fields[k];
        const char* base = blob.data() + f.offset;
        using T = typename std::decay_t<decltype(out)>::value_type;
        if constexpr (std::is_same_v<T, float>) {
          if (f.type == 'F' && f.size == 4) {
            for (std::size_t i = 0; i < n; ++i) std::memcpy(&out[first + i], base + i * step, 4);
            return;
          }
        }
        for (std::size_t i = 0; i < n; ++i) store(out, first + i, decode(base + i * step, f), f);
      };
      column(ix, c.x);
      column(iy, c.y);
      column(iz, c.z);
      column(ii, c.intensity);
      if (irgb >= 0) {
        const char* red = blob.data() + fields[irgb].offset + 2;  // bytes b, g, r, a
        for (std::size_t i = 0; i < n; ++i)
          c.intensity[first + i] = static_cast<std::uint8_t>(red[i * step]) / 255.0f;
      }
      column(il, c.label);
      column(in_, c.instance);
      column(ir, c.ring);
    }
    return c;
  }
  std::vector<double> v(fields.size());
  for (std::size_t i = 0; i < points; ++i) {
    for (std::size_t k = 0; k < fields.size(); ++k) {
      double extra = 0;
      if (!(in >> v[k])) throw Error(path, "truncated ascii data at point " + std::to_string(i));
      for (int e = 1; e < fields[k].count; ++e) in >> extra;
    }
    store(c.x, i, v[ix], fields[ix]);
    store(c.y, i, v[iy], fields[iy]);
    store(c.z, i, v[iz], fields[iz]);
    if (ii >= 0) store(c.intensity, i, v[ii], fields[ii]);
    if (irgb >= 0) c.intensity[i] = ascii_red(v[irgb], fields[irgb], path) / 255.0f;
    if (il >= 0) store(c.label, i, v[il], fields[il]);
    if (in_ >= 0) store(c.instance, i, v[in_], fields[in_]);
    if (ir >= 0) store(c.ring, i, v[ir], fields[ir]);
  }
  return c;
}

}  // namespace coopsim::dataset
