// Minimal PNG codec on zlib: one IDAT, filter 0 on write; all five filters on read.
#include <zlib.h>

#include <cstring>
#include <fstream>

#include "coopsim/common/atomic_file.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/common/image.hpp"

namespace coopsim {
namespace {

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<std::uint8_t>(v >> s));
}

std::uint32_t get_u32(const std::uint8_t* p) {
  return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) |
         std::uint32_t(p[3]);
}

void put_chunk(std::vector<std::uint8_t>& out, const char* type,
               const std::vector<std::uint8_t>& body) {
  put_u32(out, static_cast<std::uint32_t>(body.size()));
  const size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), body.begin(), body.end());
  const uLong crc = crc32(0L, out.data() + start, static_cast<uInt>(out.size() - start));
  put_u32(out, static_cast<std::uint32_t>(crc));
}

constexpr std::uint8_t kSignature[8] = {137, 80, 78, 71, 13, 10, 26, 10};

int paeth(int a, int b, int c) {
  const int p = a + b - c;
  const int pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  if (pa <= pb && pa <= pc) return a;
  return pb <= pc ? b : c;
}

}  // namespace

void write_png(const std::string& path, const Image& image) {
  if (image.channels != 1 && image.channels != 3) throw Error(path, "PNG needs 1 or 3 channels");
  const size_t row = static_cast<size_t>(image.width) * image.channels;
  std::vector<std::uint8_t> raw;
  raw.reserve((row + 1) * image.height);
  for (int y = 0; y < image.height; ++y) {
    raw.push_back(0);
    raw.insert(raw.end(), image.data.begin() + y * row, image.data.begin() + (y + 1) * row);
  }
  uLongf zsize = compressBound(static_cast<uLong>(raw.size()));
  std::vector<std::uint8_t> z(zsize);
  if (compress2(z.data(), &zsize, raw.data(), static_cast<uLong>(raw.size()), 6) != Z_OK)
    throw Error(path, "zlib compression failed");
  z.resize(zsize);

  std::vector<std::uint8_t> out(kSignature, kSignature + 8);
  std::vector<std::uint8_t> ihdr;
  put_u32(ihdr, static_cast<std::uint32_t>(image.width));
  put_u32(ihdr, static_cast<std::uint32_t>(image.height));
  ihdr.push_back(8);                            // bit depth
  ihdr.push_back(image.channels == 3 ? 2 : 0);  // colour type: RGB or gray
  ihdr.push_back(0);
  ihdr.push_back(0);
  ihdr.push_back(0);
  put_chunk(out, "IHDR", ihdr);
  put_chunk(out, "IDAT", z);
  put_chunk(out, "IEND", {});

  write_file_atomic(path, out.data(), out.size());  // a reader never sees half a PNG
}

Image read_png(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw Error(path, "cannot open PNG");
  std::vector<std::uint8_t> buf((std::istreambuf_iterator<char>(f)), {});
  if (buf.size() < 8 || std::memcmp(buf.data(), kSignature, 8) != 0)
    throw Error(path, "not a PNG file");
  size_t pos = 8;
  int width = 0, height = 0, colour = -1, depth = 0, interlace = 0;
  std::vector<std::uint8_t> idat;
  while (pos + 12 <= buf.size()) {
    const std::uint32_t len = get_u32(&buf[pos]);
    if (len > buf.size() - pos - 12) throw Error(path, "truncated PNG chunk");
    const char* type = reinterpret_cast<const char*>(&buf[pos + 4]);
    const std::uint8_t* body = &buf[pos + 8];
    if (std::memcmp(type, "IHDR", 4) == 0 && len >= 13) {
      width = static_cast<int>(get_u32(body));
      height = static_cast<int>(get_u32(body + 4));
      depth = body[8];
      colour = body[9];
      interlace = body[12];
    } else if (std::memcmp(type, "IDAT", 4) == 0) {
      idat.insert(idat.end(), body, body + len);
    } else if (std::memcmp(type, "IEND", 4) == 0) {
      break;
    }
    pos += 12 + len;
  }
  int in_ch = 0;
  switch (colour) {
    case 0:
      in_ch = 1;
      break;
    case 2:
      in_ch = 3;
      break;
    case 4:
      in_ch = 2;
      break;
    case 6:
      in_ch = 4;
      break;
    default:
      throw Error(path, "unsupported PNG colour type");
  }
  if (depth != 8 || interlace != 0 || width <= 0 || height <= 0 || width > 65536 || height > 65536)
    throw Error(path, "unsupported PNG (need 8-bit, non-interlaced)");
  const size_t row = static_cast<size_t>(width) * in_ch;
  std::vector<std::uint8_t> raw((row + 1) * height);
  uLongf raw_size = static_cast<uLongf>(raw.size());
  if (uncompress(raw.data(), &raw_size, idat.data(), static_cast<uLong>(idat.size())) != Z_OK ||
      raw_size != raw.size())
    throw Error(path, "corrupt PNG image data");

  std::vector<std::uint8_t> pix(row * height);
  for (int y = 0; y < height; ++y) {
    const std::uint8_t filter = raw[y * (row + 1)];
    const std::uint8_t* src = &raw[y * (row + 1) + 1];
    std::uint8_t* dst = &pix[y * row];
    const std::uint8_t* up = y > 0 ? &pix[(y - 1) * row] : nullptr;
    for (size_t i = 0; i < row; ++i) {
      const int a = i >= static_cast<size_t>(in_ch) ? dst[i - in_ch] : 0;
      const int b = up ? up[i] : 0;
      const int c = (up && i >= static_cast<size_t>(in_ch)) ? up[i - in_ch] : 0;
      int v = src[i];
      switch (filter) {
        case 0:
          break;
        case 1:
          v += a;
          break;
        case 2:
          v += b;
          break;
        case 3:
          v += (a + b) / 2;
          break;
        case 4:
          v += paeth(a, b, c);
          break;
        default:
          throw Error(path, "bad PNG filter type");
      }
      dst[i] = static_cast<std::uint8_t>(v);
    }
  }
  const int out_ch = (in_ch >= 3) ? 3 : 1;
  Image img(width, height, out_ch);
  for (size_t p = 0; p < static_cast<size_t>(width) * height; ++p)
    for (int c = 0; c < out_ch; ++c) img.data[p * out_ch + c] = pix[p * in_ch + c];
  return img;
}

}  // namespace coopsim
