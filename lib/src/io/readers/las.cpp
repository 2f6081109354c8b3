// LAS 1.0-1.4 (ASPRS), uncompressed: the public header block, then the point data records
// at "offset to point data". Every record format 0-10 starts with the same three int32
// X Y Z; a coordinate is X * scale + offset. Compressed LAZ is refused with a hint.
#include "io/readers/readers.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

namespace featurelines::detail {
namespace {

constexpr std::size_t kHeader12 = 227;  // the public header of LAS 1.0-1.2
constexpr std::size_t kHeader13 = 235;  // + start of waveform data
constexpr std::size_t kHeader14 = 375;  // + EVLRs and 64-bit counts

// The shortest record of each point data record format (ASPRS LAS 1.4 R15, table 7-17).
constexpr std::uint16_t kMinRecord[11] = {20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67};

// Little-endian fields, assembled by shifts so the host's byte order does not matter.
std::uint64_t bits(const unsigned char* p, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v |= std::uint64_t(p[i]) << (8 * i);
  return v;
}
std::uint16_t u16(const unsigned char* p) { return static_cast<std::uint16_t>(bits(p, 2)); }
std::uint32_t u32(const unsigned char* p) { return static_cast<std::uint32_t>(bits(p, 4)); }
std::uint64_t u64(const unsigned char* p) { return bits(p, 8); }
std::int32_t i32(const unsigned char* p) {
  const std::uint32_t u = u32(p);
  std::int32_t v;
  std::memcpy(&v, &u, 4);
  return v;
}
double f64(const unsigned char* p) {
  const std::uint64_t u = u64(p);
  double v;
  std::memcpy(&v, &u, 8);
  return v;
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

}  // namespace

PointCloud read_las(Input& in) {
  unsigned char h[kHeader14] = {};
  const std::size_t got = in.read(reinterpret_cast<char*>(h), kHeader12);
  if (got < 4 || std::memcmp(h, "LASF", 4) != 0)
    in.fail("it is not a LAS file (it does not start with 'LASF')");
  if (got < kHeader12) in.fail("the file ends inside the LAS header (it is truncated)");
  const int major = h[24], minor = h[25];
  if (major != 1 || minor > 4)
    in.fail("LAS version " + std::to_string(major) + "." + std::to_string(minor) +
            " is not supported (1.0 to 1.4 are)");
  const std::uint16_t header_size = u16(h + 94);
  const std::uint32_t point_offset = u32(h + 96);
  const unsigned format_byte = h[104];
  const std::uint16_t record_length = u16(h + 105);
  std::uint64_t count = u32(h + 107);
  if (format_byte & 0xC0)
    in.fail("it is compressed LAS (LAZ), which featurelines cannot read; convert it to "
            "uncompressed LAS first, e.g. 'las2las -i IN.laz -o OUT.las' or "
            "'pdal translate IN.laz OUT.las'");
  const unsigned format = format_byte;
  if (format > 10) in.fail("unknown LAS point data record format " + std::to_string(format));
  const std::size_t needed = minor >= 4 ? kHeader14 : minor == 3 ? kHeader13 : kHeader12;
  if (header_size < needed)
    in.fail("the header size " + std::to_string(header_size) + " is less than the " +
            std::to_string(needed) + " bytes of a LAS 1." + std::to_string(minor) + " header");
  if (needed > kHeader12 &&
      in.read(reinterpret_cast<char*>(h + kHeader12), needed - kHeader12) != needed - kHeader12)
    in.fail("the file ends inside the LAS header (it is truncated)");
  if (minor >= 4) {
    const std::uint64_t count64 = u64(h + 247);
    if (count64 != 0 || format >= 6) count = count64;
  }
  if (record_length < kMinRecord[format])
    in.fail("the point record length " + std::to_string(record_length) +
            " is shorter than the " + std::to_string(kMinRecord[format]) +
            " bytes of point format " + std::to_string(format));
  if (point_offset < header_size)
    in.fail("the offset to the point data (" + std::to_string(point_offset) +
            ") lies inside the header");
  double scale[3], offset[3];
  for (int d = 0; d < 3; ++d) {
    scale[d] = f64(h + 131 + 8 * d);
    offset[d] = f64(h + 155 + 8 * d);
    if (!std::isfinite(scale[d]) || scale[d] == 0 || !std::isfinite(offset[d]))
      in.fail(std::string("the ") + "xyz"[d] + " scale or offset is zero or not finite");
  }
  // Before anything is allocated: do the declared records fit in the file?
  if (point_offset > in.size() ||
      !fits(count, record_length, in.size() - point_offset) ||
      count > std::numeric_limits<std::uint32_t>::max())
    in.fail("the header declares " + std::to_string(count) + " points of " +
            std::to_string(record_length) + " bytes from byte " + std::to_string(point_offset) +
            ", more than the file's " + std::to_string(in.size()) +
            " bytes hold (it is truncated or the header is wrong)");
  if (!in.skip(point_offset - in.position()))
    in.fail("the file ends before its point data (it is truncated)");

  PointCloud cloud;
  cloud.points.reserve(static_cast<std::size_t>(count));
  const std::size_t per_block = std::max<std::size_t>(1, (std::size_t(1) << 20) / record_length);
  std::vector<char> block(std::min<std::uint64_t>(per_block, count) * record_length);
  double largest = 0;
  std::uint64_t done = 0;
  while (done < count) {
    const std::size_t want =
        static_cast<std::size_t>(std::min<std::uint64_t>(per_block, count - done));
    const std::size_t bytes = in.read(block.data(), want * record_length);
    const std::size_t whole = bytes / record_length;
    for (std::size_t r = 0; r < whole; ++r) {
      const unsigned char* record =
          reinterpret_cast<const unsigned char*>(block.data()) + r * record_length;
      double c[3];
      for (int d = 0; d < 3; ++d) {
        c[d] = i32(record + 4 * d) * scale[d] + offset[d];
        check_binary_coordinate(in, c[d], "coordinate", done + r);
        largest = std::max(largest, std::fabs(c[d]));
      }
      cloud.points.emplace_back(static_cast<float>(c[0]), static_cast<float>(c[1]),
                                static_cast<float>(c[2]));
    }
    done += whole;
    if (whole < want)
      in.fail("the file ends after " + std::to_string(done) + " of the " + std::to_string(count) +
              " points its header declares (it is truncated)");
  }
  cloud.description = "LAS " + std::to_string(major) + "." + std::to_string(minor) +
                      ", point format " + std::to_string(format) + ": " +
                      std::to_string(count) + " points, scale " + number(scale[0]) + " " +
                      number(scale[1]) + " " + number(scale[2]) + ", offset " +
                      number(offset[0]) + " " + number(offset[1]) + " " + number(offset[2]);
  // The points are floats: far from the origin they lose the file's resolution.
  const double float_step = largest * std::ldexp(1.0, -23);
  const double finest = std::min({std::fabs(scale[0]), std::fabs(scale[1]), std::fabs(scale[2])});
  if (float_step > finest)
    cloud.description += "; coordinates up to " + number(largest) +
                         " are stored as floats with steps of " + number(float_step) +
                         ", coarser than the file's " + number(finest) +
                         " (move the cloud near the origin first for full precision)";
  return cloud;
}

}  // namespace featurelines::detail
