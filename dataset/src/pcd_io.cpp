#include "coopsim/dataset/pcd_io.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "coopsim/common/error.hpp"

namespace coopsim::dataset {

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
      << "FIELDS x y z intensity label instance ring\n"
      << "SIZE 4 4 4 4 1 4 2\n"
      << "TYPE F F F F U I U\n"
      << "COUNT 1 1 1 1 1 1 1\n"
      << "WIDTH " << n << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\n"
      << "POINTS " << n << "\nDATA binary\n";
  constexpr std::size_t kStep = 23;
  std::vector<char> buf(n * kStep);
  for (std::size_t i = 0; i < n; ++i) {
    char* p = buf.data() + i * kStep;
    std::memcpy(p + 0, &c.x[i], 4);
    std::memcpy(p + 4, &c.y[i], 4);
    std::memcpy(p + 8, &c.z[i], 4);
    std::memcpy(p + 12, &c.intensity[i], 4);
    std::memcpy(p + 16, &c.label[i], 1);
    std::memcpy(p + 17, &c.instance[i], 4);
    std::memcpy(p + 21, &c.ring[i], 2);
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

}  // namespace

PointCloud read_pcd(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path, "cannot open point cloud");
  std::vector<Field> fields;
  std::size_t points = 0;
  bool have_points = false;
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
  int ix = -1, iy = -1, iz = -1, ii = -1, il = -1, in_ = -1, ir = -1;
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
  }
  if (ix < 0 || iy < 0 || iz < 0) throw Error(path, "PCD without x, y, z fields");
  if (points == 0) throw Error(path, "empty point cloud (POINTS 0)");

  PointCloud c;
  c.reserve(points);
  std::vector<double> v(fields.size());
  std::vector<char> buf(step);
  for (std::size_t i = 0; i < points; ++i) {
    if (data == "binary") {
      if (!in.read(buf.data(), static_cast<std::streamsize>(step)))
        throw Error(path, "truncated: " + std::to_string(i) + " of " + std::to_string(points) +
                              " points present");
      for (std::size_t k = 0; k < fields.size(); ++k)
        v[k] = decode(buf.data() + fields[k].offset, fields[k]);
    } else {
      for (std::size_t k = 0; k < fields.size(); ++k) {
        double extra = 0;
        if (!(in >> v[k])) throw Error(path, "truncated ascii data at point " + std::to_string(i));
        for (int e = 1; e < fields[k].count; ++e) in >> extra;
      }
    }
    auto get = [&](int k, double dflt) { return k < 0 ? dflt : v[k]; };
    c.push_back(static_cast<float>(v[ix]), static_cast<float>(v[iy]), static_cast<float>(v[iz]),
                static_cast<float>(get(ii, 0.0)),
                static_cast<SemanticLabel>(static_cast<std::uint8_t>(get(il, 0.0))),
                static_cast<std::int32_t>(get(in_, kNoInstance)),
                static_cast<std::uint16_t>(get(ir, 0.0)));
  }
  return c;
}

}  // namespace coopsim::dataset
