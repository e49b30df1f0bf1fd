#include "engine/io/io_detail.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#include <Eigen/Geometry>

#include "engine/core/error.h"

namespace headscan::io_detail {

namespace {

// Closes a POSIX descriptor on every path out of a function.
struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

std::string errnoText(int err) {
  return std::strerror(err);
}

}  // namespace

std::string readFileBytes(const fs::path& file, std::size_t maxBytes) {
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw InputError(file, "cannot access (" + ec.message() + ")");
  if (!fs::exists(st)) throw InputError(file, "no such file");
  if (fs::is_directory(st)) throw InputError(file, "is a directory, not a file");
  if (!fs::is_regular_file(st)) throw InputError(file, "not a regular file");

  Fd in;
  in.fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (in.fd < 0) throw InputError(file, "cannot open for reading (" + errnoText(errno) + ")");
  struct stat info {};
  if (::fstat(in.fd, &info) != 0) throw InputError(file, "cannot read (" + errnoText(errno) + ")");
  if (info.st_size == 0) throw InputError(file, "empty file");

  std::string bytes(std::min(static_cast<std::size_t>(info.st_size), maxBytes), '\0');
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::read(in.fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputError(file, "cannot read (" + errnoText(errno) + ")");
    }
    if (n == 0) break;  // shrank while we read it; parse what is there
    done += static_cast<std::size_t>(n);
  }
  bytes.resize(done);
  if (bytes.empty()) throw InputError(file, "empty file");
  return bytes;
}

std::string lowerExtension(const fs::path& file) {
  std::string ext = file.extension().string();
  if (!ext.empty() && ext.front() == '.') ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

void writeFileAtomic(const fs::path& file, std::string_view bytes, bool durable) {
  const fs::path tmp = file.string() + ".tmp-" + std::to_string(::getpid());
  Fd out;
  out.fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (out.fd < 0) throw InputError(file, "cannot write (" + errnoText(errno) + ")");
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(out.fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::unlink(tmp.c_str());
      throw InputError(file, "cannot write (" + errnoText(err) + ")");
    }
    done += static_cast<std::size_t>(n);
  }
  if (durable && ::fsync(out.fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw InputError(file, "cannot write (" + errnoText(err) + ")");
  }
  if (::close(out.fd) != 0) {
    out.fd = -1;
    const int err = errno;
    ::unlink(tmp.c_str());
    throw InputError(file, "cannot write (" + errnoText(err) + ")");
  }
  out.fd = -1;
  if (::rename(tmp.c_str(), file.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw InputError(file, "cannot write (" + errnoText(err) + ")");
  }
  if (durable) {
    // The rename itself is durable only once the directory is flushed.
    const fs::path dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
    Fd d;
    d.fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (d.fd >= 0) ::fsync(d.fd);
  }
}

void warn(MeshReadReport* report, const fs::path& file, const std::string& text) {
  if (report) report->warnings.push_back(file.string() + ": " + text);
}

std::size_t lineOf(const char* begin, const char* at) {
  return 1 + static_cast<std::size_t>(std::count(begin, at, '\n'));
}

void finishMesh(const fs::path& file, TriangleMesh& mesh, MeshReadReport* report) {
  if (mesh.faces.empty()) {
    if (mesh.vertices.empty()) throw InputError(file, "no vertices and no faces");
    throw InputError(file, "no faces (" + std::to_string(mesh.vertices.size()) +
                               " vertices only: a point cloud, not a mesh)");
  }
  const std::size_t n = mesh.vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3f& v = mesh.vertices[i];
    if (!std::isfinite(v.x()) || !std::isfinite(v.y()) || !std::isfinite(v.z()))
      throw InputError(file, "vertex " + std::to_string(i) + " has a non-finite coordinate (" +
                                 std::to_string(v.x()) + ", " + std::to_string(v.y()) + ", " +
                                 std::to_string(v.z()) + ")");
  }
  std::vector<char> used(n, 0);
  std::size_t repeated = 0;
  std::size_t zeroArea = 0;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const Vec3i& t = mesh.faces[f];
    for (int k = 0; k < 3; ++k) {
      if (t[k] < 0 || static_cast<std::size_t>(t[k]) >= n)
        throw InputError(file, "face " + std::to_string(f) + " refers to vertex " +
                                   std::to_string(t[k]) + ", out of range (the file has " +
                                   std::to_string(n) + " vertices)");
      used[static_cast<std::size_t>(t[k])] = 1;
    }
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
      ++repeated;
      continue;
    }
    // Float differences are exact in double and their products are too, so an
    // exactly collinear triangle gives exactly zero here.
    const Vec3d a = mesh.vertices[t[0]].cast<double>();
    const Vec3d e1 = mesh.vertices[t[1]].cast<double>() - a;
    const Vec3d e2 = mesh.vertices[t[2]].cast<double>() - a;
    if (e1.cross(e2).squaredNorm() == 0.0) ++zeroArea;
  }
  if (repeated > 0)
    warn(report, file, std::to_string(repeated) + " faces repeat a vertex index (kept)");
  if (zeroArea > 0) warn(report, file, std::to_string(zeroArea) + " zero-area faces (kept)");
  const auto unused = static_cast<std::size_t>(std::count(used.begin(), used.end(), 0));
  if (unused > 0)
    warn(report, file, std::to_string(unused) + " vertices are used by no face (kept)");
  if (!mesh.normals.empty() && mesh.normals.size() != n) mesh.normals.clear();
  if (!mesh.colors.empty() && mesh.colors.size() != n) mesh.colors.clear();
  if (!mesh.quality.empty() && mesh.quality.size() != n) mesh.quality.clear();
}

void appendFloat(std::string& out, float v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

void appendInt(std::string& out, long long v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

std::string shown(std::string_view tok) {
  std::string s(tok.substr(0, 40));
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
  return "'" + s + (tok.size() > 40 ? "...'" : "'");
}

}  // namespace headscan::io_detail
