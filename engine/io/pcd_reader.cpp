// PCD point clouds through PCL's reader (every encoding: ascii, binary,
// binary_compressed with LZF). The only translation unit of engine/io that
// includes PCL. Before PCL sees the file its header is checked here, so that
// a count larger than the file is reported as such instead of PCL allocating
// for it, and so that every failure carries the file name.

#include <pcl/PCLPointCloud2.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>

#include <cmath>
#include <cstring>

#include "engine/core/error.h"
#include "engine/io/formats.h"
#include "engine/io/io_detail.h"

namespace headscan::io_detail {

namespace {

std::string shown(std::string_view tok) {
  std::string s(tok.substr(0, 40));
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
  return "'" + s + (tok.size() > 40 ? "...'" : "'");
}

struct PcdHeader {
  std::uint64_t points = 0;
  std::uint64_t pointStep = 0;
  std::string data;
  std::size_t bodyOffset = 0;
};

std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  TextScanner t(line.data(), line.data() + line.size());
  for (auto w = t.token(); !w.empty(); w = t.token())
    out.push_back(w);
  return out;
}

PcdHeader checkHeader(const fs::path& file, const std::string& bytes) {
  PcdHeader h;
  std::vector<std::uint64_t> sizes, counts;
  std::vector<std::string_view> fields, types;
  std::uint64_t width = 0, height = 1;
  bool havePoints = false;
  std::size_t pos = 0;
  // Real headers are about 200 bytes; 64 KiB leaves room for long field lists.
  constexpr std::size_t kMaxHeader = 64 * 1024;
  while (true) {
    if (pos >= bytes.size() || pos > kMaxHeader)
      throw InputError(file, "truncated header (no DATA line)");
    std::size_t stop = bytes.find('\n', pos);
    const std::size_t lineEnd = stop == std::string::npos ? bytes.size() : stop;
    const std::string_view line(bytes.data() + pos, lineEnd - pos);
    pos = stop == std::string::npos ? bytes.size() : stop + 1;
    // A PCD header is ASCII text. PCL parses it with iostreams and was seen
    // (fuzz_pcd) to ask for a 100-TB string behind a VIEWPOINT line holding
    // bytes 0xFF; nothing but text reaches it.
    for (const char c : line) {
      const auto u = static_cast<unsigned char>(c);
      if (u >= 127 || (u < 32 && c != '\t' && c != '\r'))
        throw InputError(file, "not a PCD file (a byte that is not text in the header line " +
                                   shown(line) + ")");
    }
    // PCL splits a header line at blanks and ends its header at a line whose
    // first piece is empty: one starting with a space, tab or CR. It then
    // reads the body with no fields and crashed on a null pointer (fuzz_pcd).
    if (!line.empty() && (line.front() == ' ' || line.front() == '\t' || line.front() == '\r'))
      throw InputError(
          file, "header line " + shown(line) + " starts with a blank (PCL ends the header there)");
    const auto w = words(line);
    if (w.empty() || w[0].front() == '#') continue;
    auto numbers = [&](std::vector<std::uint64_t>& out) {
      for (std::size_t i = 1; i < w.size(); ++i) {
        std::uint64_t v = 0;
        if (!parseNumber(w[i], v))
          throw InputError(file,
                           "bad number " + shown(w[i]) + " in the " + std::string(w[0]) + " line");
        out.push_back(v);
      }
    };
    auto one = [&](std::uint64_t& v) {
      if (w.size() != 2 || !parseNumber(w[1], v))
        throw InputError(file, "bad " + std::string(w[0]) + " line " + shown(line));
    };
    if (w[0] == "FIELDS")
      fields.insert(fields.end(), w.begin() + 1, w.end());
    else if (w[0] == "TYPE")
      types.insert(types.end(), w.begin() + 1, w.end());
    else if (w[0] == "SIZE")
      numbers(sizes);
    else if (w[0] == "COUNT")
      numbers(counts);
    else if (w[0] == "WIDTH")
      one(width);
    else if (w[0] == "HEIGHT")
      one(height);
    else if (w[0] == "POINTS") {
      one(h.points);
      havePoints = true;
    } else if (w[0] == "DATA") {
      if (w.size() != 2) throw InputError(file, "bad DATA line " + shown(line));
      h.data = std::string(w[1]);
      h.bodyOffset = pos;
      // PCL's readHeader goes on reading lines after DATA while they are
      // empty, comments or header keywords (it stops at the first other
      // line), so a body starting with "POINTS..." rewrites the header PCL
      // uses after ours was checked (fuzz_pcd: a 1e18-byte allocation).
      for (std::size_t at = pos; at < bytes.size();) {
        const std::size_t nl = bytes.find('\n', at);
        const std::string_view next(bytes.data() + at,
                                    (nl == std::string::npos ? bytes.size() : nl) - at);
        std::size_t i = 0;
        while (i < next.size() && (next[i] == ' ' || next[i] == '\t' || next[i] == '\r'))
          ++i;
        const std::string_view tok = next.substr(i);
        if (tok.empty() || tok.front() == '#') {
          if (nl == std::string::npos) break;
          at = nl + 1;
          continue;
        }
        for (const char* key : {"VERSION", "FIELDS", "COLUMNS", "SIZE", "TYPE", "COUNT", "WIDTH",
                                "HEIGHT", "VIEWPOINT", "POINTS", "DATA"})
          if (tok.starts_with(key))
            throw InputError(file, "a header keyword " + shown(key) + " after the DATA line");
        break;
      }
      break;
    } else if (w[0] == "VIEWPOINT") {
      // tx ty tz qw qx qy qz
      double v = 0;
      bool ok = w.size() == 8;
      for (std::size_t i = 1; ok && i < w.size(); ++i)
        ok = parseNumber(w[i], v) && std::isfinite(v);
      if (!ok) throw InputError(file, "bad VIEWPOINT line " + shown(line) + " (7 finite numbers)");
    } else if (w[0] != "VERSION") {
      throw InputError(file, "not a PCD file (unknown header line " + shown(line) + ")");
    }
  }
  if (!havePoints) h.points = width * height;
  if (sizes.empty()) throw InputError(file, "no SIZE line in the PCD header");
  if (counts.empty()) counts.assign(sizes.size(), 1);
  if (counts.size() != sizes.size())
    throw InputError(file, "SIZE and COUNT lines list different numbers of fields");
  // PCL lays the point out from SIZE x COUNT but converts each field by the
  // type it makes of TYPE and SIZE; where they disagree (a size of 0 or 3, a
  // 'B' or an unknown letter) its reader works on sizes other than the
  // buffer's, and the fuzzer saw the heap corrupted behind such files. So
  // every field must be one PCL and this reader agree on.
  if (fields.size() != sizes.size() || types.size() != sizes.size())
    throw InputError(file, "FIELDS, SIZE and TYPE lines list different numbers of fields (" +
                               std::to_string(fields.size()) + ", " + std::to_string(sizes.size()) +
                               ", " + std::to_string(types.size()) + ")");
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    const std::string_view t = types[i];
    const std::uint64_t sz = sizes[i];
    const bool sizeOk = sz == 1 || sz == 2 || sz == 4 || sz == 8;
    const bool typeOk = t == "I" || t == "U" || (t == "F" && (sz == 4 || sz == 8));
    if (!sizeOk || !typeOk)
      throw InputError(file, "field " + shown(fields[i]) + " has TYPE " + shown(t) + " and SIZE " +
                                 std::to_string(sz) +
                                 " (I or U of 1, 2, 4 or 8 bytes, F of 4 or 8)");
    if (counts[i] == 0 || counts[i] > 1'000'000)
      throw InputError(file, "field " + shown(fields[i]) + " has COUNT " +
                                 std::to_string(counts[i]) + " (1 to 1000000)");
    h.pointStep += sizes[i] * counts[i];
  }
  // PCL keeps WIDTH and HEIGHT in 32 bits; larger values would wrap there.
  if (width > 0x7fffffff || height > 0x7fffffff)
    throw InputError(file, "WIDTH or HEIGHT beyond 2^31 in the PCD header");
  if (havePoints && h.points != width * height)
    throw InputError(file, "POINTS " + std::to_string(h.points) + " is not WIDTH x HEIGHT (" +
                               std::to_string(width) + " x " + std::to_string(height) + ")");
  if (h.data != "ascii" && h.data != "binary" && h.data != "binary_compressed")
    throw InputError(
        file, "unsupported PCD DATA " + shown(h.data) + " (ascii, binary or binary_compressed)");
  const long double left = static_cast<long double>(bytes.size() - h.bodyOffset);
  const long double need = static_cast<long double>(h.points) * h.pointStep;
  if (h.data == "binary" && need > left)
    throw InputError(file, "header declares " + std::to_string(h.points) + " points (" +
                               std::to_string(static_cast<std::uint64_t>(need)) +
                               " bytes), but only " + std::to_string(bytes.size() - h.bodyOffset) +
                               " bytes follow the header");
  // An ascii body is text; PCL's ascii reader dereferenced a null pointer
  // on one holding a NUL byte (fuzz_pcd).
  if (h.data == "ascii")
    for (std::size_t i = h.bodyOffset; i < bytes.size(); ++i) {
      const auto u = static_cast<unsigned char>(bytes[i]);
      if (u >= 127 || (u < 32 && !isSpace(bytes[i])))
        throw InputError(
            file, "a byte that is not text in the ascii body at offset " + std::to_string(i));
    }
  if (h.data == "ascii" && static_cast<long double>(h.points) * 2 > left + 1)
    throw InputError(
        file, "header declares " + std::to_string(h.points) + " points, more than the file holds");
  if (h.data == "binary_compressed") {
    if (left < 8) throw InputError(file, "truncated body (no compressed sizes after the header)");
    std::uint32_t sz[2];
    std::memcpy(sz, bytes.data() + h.bodyOffset, 8);
    if (static_cast<long double>(sz[0]) > left - 8)
      throw InputError(file, "truncated body: compressed data of " + std::to_string(sz[0]) +
                                 " bytes, but only " +
                                 std::to_string(bytes.size() - h.bodyOffset - 8) + " follow");
    if (static_cast<long double>(sz[1]) != need)
      throw InputError(file, "header declares " + std::to_string(h.points) + " points (" +
                                 std::to_string(static_cast<std::uint64_t>(need)) +
                                 " bytes), but the compressed block holds " +
                                 std::to_string(sz[1]) + " bytes");
    // LZF expands at most about 100 times; a larger claim is corrupt.
    if (static_cast<long double>(sz[1]) > 100.0L * sz[0] + 1024)
      throw InputError(file, "corrupt compressed block (claims " + std::to_string(sz[1]) +
                                 " bytes from " + std::to_string(sz[0]) + ")");
  }
  return h;
}

const pcl::PCLPointField* field(const pcl::PCLPointCloud2& c, const char* name) {
  for (const auto& f : c.fields)
    if (f.name == name) return &f;
  return nullptr;
}

double readField(const std::uint8_t* p, const pcl::PCLPointField& f) {
  switch (f.datatype) {
    case pcl::PCLPointField::FLOAT32: {
      float v;
      std::memcpy(&v, p + f.offset, 4);
      return v;
    }
    case pcl::PCLPointField::FLOAT64: {
      double v;
      std::memcpy(&v, p + f.offset, 8);
      return v;
    }
    default:
      return std::numeric_limits<double>::quiet_NaN();
  }
}

// Restores PCL's console verbosity: PCL prints its own errors, which would
// duplicate (without the context) the InputError this reader throws.
struct QuietPcl {
  pcl::console::VERBOSITY_LEVEL old = pcl::console::getVerbosityLevel();
  QuietPcl() { pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS); }
  ~QuietPcl() { pcl::console::setVerbosityLevel(old); }
};

}  // namespace

PointCloud readPcd(const fs::path& file, const std::string& bytes, MeshReadReport* report) {
  checkHeader(file, bytes);

  pcl::PCLPointCloud2 c;
  {
    QuietPcl quiet;
    pcl::PCDReader reader;
    Eigen::Vector4f origin;
    Eigen::Quaternionf orientation;
    int version = 0;
    int rc = -1;
    try {
      rc = reader.read(file.string(), c, origin, orientation, version);
    } catch (const std::exception& e) {
      throw InputError(file, std::string("PCL cannot read it (") + e.what() + ")");
    }
    if (rc < 0) throw InputError(file, "PCL cannot read it (malformed or truncated PCD)");
  }
  const auto* fx = field(c, "x");
  const auto* fy = field(c, "y");
  const auto* fz = field(c, "z");
  if (!fx || !fy || !fz) throw InputError(file, "no x, y and z fields");
  for (const auto* f : {fx, fy, fz})
    if (f->datatype != pcl::PCLPointField::FLOAT32 && f->datatype != pcl::PCLPointField::FLOAT64)
      throw InputError(file, "field " + f->name + " is not floating point");
  const auto* nx = field(c, "normal_x");
  const auto* ny = field(c, "normal_y");
  const auto* nz = field(c, "normal_z");
  const bool normals = nx && ny && nz;
  const pcl::PCLPointField* rgb = field(c, "rgb");
  if (!rgb) rgb = field(c, "rgba");
  const std::size_t n = static_cast<std::size_t>(c.width) * c.height;
  if (c.data.size() < n * c.point_step)
    throw InputError(file, "truncated body (PCL read fewer bytes than the header declares)");

  PointCloud cloud;
  cloud.points.reserve(n);
  if (normals) cloud.normals.reserve(n);
  if (rgb) cloud.colors.reserve(n);
  std::size_t dropped = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* p = c.data.data() + i * c.point_step;
    // Checked after the conversion: a finite double field (1e300) is no
    // finite float (found by tests/fuzz/fuzz_pcd).
    const Vec3f v = Vec3d(readField(p, *fx), readField(p, *fy), readField(p, *fz)).cast<float>();
    // Organised Kinect clouds mark pixels without depth with NaN.
    if (!v.allFinite()) {
      ++dropped;
      continue;
    }
    cloud.points.push_back(v);
    if (normals)
      cloud.normals.emplace_back(static_cast<float>(readField(p, *nx)),
                                 static_cast<float>(readField(p, *ny)),
                                 static_cast<float>(readField(p, *nz)));
    if (rgb) {
      // PCL packs colour as 0x00RRGGBB (rgb, stored in a float's bits) or
      // 0xAARRGGBB (rgba, uint32); both read as the same four bytes.
      std::uint32_t packed;
      std::memcpy(&packed, p + rgb->offset, 4);
      cloud.colors.emplace_back(static_cast<std::uint8_t>((packed >> 16) & 0xFF),
                                static_cast<std::uint8_t>((packed >> 8) & 0xFF),
                                static_cast<std::uint8_t>(packed & 0xFF));
    }
  }
  if (dropped > 0 && report)
    report->warnings.push_back(file.string() + ": dropped " + std::to_string(dropped) + " of " +
                               std::to_string(n) + " points with non-finite coordinates");
  if (cloud.points.empty()) throw InputError(file, "no finite points");
  return cloud;
}

}  // namespace headscan::io_detail
