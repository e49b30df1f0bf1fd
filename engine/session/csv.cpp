// Text helpers of the session format: exact number formatting, line
// splitting that notices a cut-off last line, pose lines, and a cheap check
// that a PNG file is whole.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <system_error>

#include "engine/core/error.h"
#include "engine/session/session_internal.h"

namespace headscan::session_detail {

std::string formatDouble(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

bool parseDouble(std::string_view text, double& out) {
  if (text.empty()) return false;
  // from_chars rejects a leading '+', which other tools write; accept it.
  if (text.front() == '+') text.remove_prefix(1);
  const auto r = std::from_chars(text.data(), text.data() + text.size(), out);
  return r.ec == std::errc() && r.ptr == text.data() + text.size() && std::isfinite(out);
}

bool parseInt64(std::string_view text, std::int64_t& out) {
  if (text.empty()) return false;
  if (text.front() == '+') text.remove_prefix(1);
  const auto r = std::from_chars(text.data(), text.data() + text.size(), out);
  return r.ec == std::errc() && r.ptr == text.data() + text.size();
}

std::string readWholeFile(const std::filesystem::path& file) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (!std::filesystem::exists(status)) throw InputError(file, "does not exist");
  if (std::filesystem::is_directory(status))
    throw InputError(file, "is a directory, expected a file");
  if (!std::filesystem::is_regular_file(status)) throw InputError(file, "is not a regular file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, "cannot be opened for reading (permissions?)");
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw InputError(file, "read error");
  return s.str();
}

std::vector<TextLine> splitLines(const std::string& content) {
  std::vector<TextLine> lines;
  std::size_t start = 0;
  int number = 0;
  while (start < content.size()) {
    ++number;
    const std::size_t nl = content.find('\n', start);
    TextLine line;
    line.number = number;
    if (nl == std::string::npos) {
      line.text = std::string_view(content).substr(start);
      line.terminated = false;
      start = content.size();
    } else {
      line.text = std::string_view(content).substr(start, nl - start);
      start = nl + 1;
    }
    if (!line.text.empty() && line.text.back() == '\r') line.text.remove_suffix(1);
    lines.push_back(line);
  }
  return lines;
}

std::vector<std::string_view> splitFields(std::string_view line, char sep) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t p = line.find(sep, start);
    if (p == std::string_view::npos) {
      fields.push_back(line.substr(start));
      return fields;
    }
    fields.push_back(line.substr(start, p - start));
    start = p + 1;
  }
}

std::vector<std::string_view> splitBlanks(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t'))
      ++i;
    if (i >= line.size()) break;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t')
      ++j;
    fields.push_back(line.substr(i, j - i));
    i = j;
  }
  return fields;
}

WarningCollector::~WarningCollector() {
  if (count_ > maxNamed_) {
    sink_.push_back(file_ + ": " + std::to_string(count_ - maxNamed_) +
                    " more problem lines skipped (" + std::to_string(count_) + " in all)");
  }
}

void WarningCollector::add(int line, const std::string& what) {
  ++count_;
  if (count_ > maxNamed_) return;
  if (line > 0) {
    sink_.push_back(file_ + ":" + std::to_string(line) + ": " + what);
  } else {
    sink_.push_back(file_ + ": " + what);
  }
}

std::string formatPoseTum(const Pose& pose) {
  const Eigen::Quaterniond q(pose.linear());
  const Eigen::Vector3d t = pose.translation();
  std::string s;
  for (double v : {t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()}) {
    if (!s.empty()) s += ' ';
    s += formatDouble(v);
  }
  return s;
}

bool parsePoseTum(const std::vector<std::string_view>& fields, std::size_t first, Pose& out,
                  std::string& why) {
  if (fields.size() != first + 7) {
    why =
        "expected " + std::to_string(first + 7) + " fields, found " + std::to_string(fields.size());
    return false;
  }
  double v[7];
  for (int k = 0; k < 7; ++k) {
    if (!parseDouble(fields[first + k], v[k])) {
      why.assign(1, '\'');
      why += fields[first + k];
      why += "' is not a finite number";
      return false;
    }
  }
  const Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);  // Eigen's constructor takes w first
  // Files round to 4 decimals (TUM) or keep every digit (ours); anything
  // further from unit length than that is not a rotation someone meant.
  if (std::abs(q.norm() - 1.0) > 1e-2) {
    why = "quaternion has length " + formatDouble(q.norm()) + ", expected 1";
    return false;
  }
  out = poseFromTranslationQuaternion({v[0], v[1], v[2]}, q);
  return true;
}

std::map<int, Pose> readIndexedPoses(const std::filesystem::path& file,
                                     std::vector<std::string>& warnings) {
  std::map<int, Pose> poses;
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return poses;
  const std::string content = readWholeFile(file);
  WarningCollector warn(warnings, file.string());
  for (const TextLine& line : splitLines(content)) {
    if (line.text.empty() || line.text.front() == '#') continue;
    if (!line.terminated) {
      warn.add(line.number, "last line is cut off (no newline), skipped");
      continue;
    }
    const auto fields = splitBlanks(line.text);
    std::int64_t frame = -1;
    if (fields.empty() || !parseInt64(fields[0], frame) || frame < 0 || frame > 1'000'000'000) {
      warn.add(line.number, "frame index is not a non-negative integer, line skipped");
      continue;
    }
    Pose pose;
    std::string why;
    if (!parsePoseTum(fields, 1, pose, why)) {
      warn.add(line.number, why + ", line skipped");
      continue;
    }
    if (!poses.emplace(static_cast<int>(frame), pose).second) {
      warn.add(line.number, "frame " + std::to_string(frame) + " listed twice, kept the first");
    }
  }
  return poses;
}

namespace {
std::uint32_t bigEndian32(const unsigned char* p) {
  return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) |
         std::uint32_t(p[3]);
}
}  // namespace

std::string checkPngFile(const std::filesystem::path& file, int expectedWidth, int expectedHeight) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (!std::filesystem::exists(status)) return "file is missing";
  if (!std::filesystem::is_regular_file(status)) return "is not a regular file";
  const auto size = std::filesystem::file_size(file, ec);
  if (ec) return "cannot read its size";
  std::ifstream in(file, std::ios::binary);
  if (!in) return "cannot be opened for reading";
  // Signature (8) + IHDR chunk (4 length + 4 type + 13 data + 4 CRC) + IEND (12).
  if (size < 8 + 25 + 12) return "is truncated (" + std::to_string(size) + " bytes)";
  unsigned char head[33];
  in.read(reinterpret_cast<char*>(head), sizeof head);
  if (!in) return "cannot be read";
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (!std::equal(kSignature, kSignature + 8, head)) return "is not a PNG file";
  if (bigEndian32(head + 8) != 13 ||
      std::string_view(reinterpret_cast<char*>(head + 12), 4) != "IHDR")
    return "is not a PNG file (no IHDR chunk)";
  const auto width = bigEndian32(head + 16);
  const auto height = bigEndian32(head + 20);
  const int bitDepth = head[24];
  const int colourType = head[25];
  if (colourType != 0 || (bitDepth != 16 && bitDepth != 8))
    return "is not a one-channel 8/16-bit PNG (bit depth " + std::to_string(bitDepth) +
           ", colour type " + std::to_string(colourType) + ")";
  if (width != static_cast<std::uint32_t>(expectedWidth) ||
      height != static_cast<std::uint32_t>(expectedHeight))
    return "is " + std::to_string(width) + " x " + std::to_string(height) + ", the session's are " +
           std::to_string(expectedWidth) + " x " + std::to_string(expectedHeight);
  // A whole PNG ends with the empty IEND chunk; a cut-off one does not.
  static const unsigned char kIend[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};
  unsigned char tail[12];
  in.seekg(static_cast<std::streamoff>(size - 12));
  in.read(reinterpret_cast<char*>(tail), sizeof tail);
  if (!in || !std::equal(kIend, kIend + 12, tail))
    return "is truncated (no IEND chunk at its end, " + std::to_string(size) + " bytes)";
  return {};
}

bool isSafeRelativePath(std::string_view file) {
  if (file.empty() || file.front() == '/') return false;
  const std::filesystem::path p{std::string(file)};
  for (const auto& part : p) {
    if (part == "..") return false;
  }
  return true;
}

bool isGapStreamName(std::string_view name) {
  if (name.empty() || name.size() > 32) return false;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

}  // namespace headscan::session_detail
