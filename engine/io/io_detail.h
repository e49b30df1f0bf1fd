#pragma once
// Internal helpers shared by the format readers and writers of engine/io.
// Not part of the public API: include only from engine/io/*.cpp.

#include <charconv>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "engine/core/mesh.h"
#include "engine/io/mesh_io.h"

namespace headscan::io_detail {

namespace fs = std::filesystem;

/// The whole file in memory. Throws InputError naming the file when it does
/// not exist, is a directory or another non-regular file, cannot be opened
/// (permission) or read, or is empty. `maxBytes` reads only the start
/// (enough for a header).
std::string readFileBytes(const fs::path& file, std::size_t maxBytes = SIZE_MAX);

/// Lower-case extension without the dot ("ply").
std::string lowerExtension(const fs::path& file);

/// Writes `bytes` to a temporary file beside `file` and renames it into
/// place, so a file under its final name is always complete. `durable`
/// also flushes the file and its directory to the disk (fsync) first, so
/// the file survives a power cut once this returns.
/// @throws InputError naming the file when it cannot be written.
void writeFileAtomic(const fs::path& file, std::string_view bytes, bool durable = false);

/// Checks what every mesh reader must guarantee before handing a mesh out:
/// at least one face, finite coordinates, indices in range, attribute
/// lengths. Zero-area and repeated-index faces and unused vertices become
/// warnings in `report`. @throws InputError naming the file.
void finishMesh(const fs::path& file, TriangleMesh& mesh, MeshReadReport* report);

/// Adds a warning "<file>: <text>" to the report, when there is one.
void warn(MeshReadReport* report, const fs::path& file, const std::string& text);

/// 1-based line number of `at` inside [begin, ...), for error messages.
std::size_t lineOf(const char* begin, const char* at);

inline bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}
inline bool isBlank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

/// A token scanner over text in memory: std::from_chars, no locale, no copies.
/// This is what makes big ASCII files fast; iostream extraction is several
/// times slower.
struct TextScanner {
  const char* begin;
  const char* p;
  const char* end;

  TextScanner(const char* b, const char* e) : begin(b), p(b), end(e) {}
  bool atEnd() const { return p >= end; }
  void skipSpace() {
    while (p < end && isSpace(*p))
      ++p;
  }
  /// Skips blanks on the current line only.
  void skipBlank() {
    while (p < end && isBlank(*p))
      ++p;
  }
  void skipLine() {
    while (p < end && *p != '\n')
      ++p;
    if (p < end) ++p;
  }
  bool atLineEnd() const { return p >= end || *p == '\n'; }
  /// The next whitespace-delimited token (empty at the end).
  std::string_view token() {
    skipSpace();
    const char* s = p;
    while (p < end && !isSpace(*p))
      ++p;
    return {s, static_cast<std::size_t>(p - s)};
  }
  /// The next token on the current line (empty at the line's end).
  std::string_view lineToken() {
    skipBlank();
    const char* s = p;
    while (p < end && !isSpace(*p))
      ++p;
    return {s, static_cast<std::size_t>(p - s)};
  }
  std::size_t line() const { return lineOf(begin, p); }
};

/// Parses a whole token as a number; false when it is not one. Accepts a
/// leading '+', which from_chars does not.
template <typename T>
bool parseNumber(std::string_view tok, T& value) {
  if (!tok.empty() && tok.front() == '+') tok.remove_prefix(1);
  if (tok.empty()) return false;
  const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), value);
  return r.ec == std::errc() && r.ptr == tok.data() + tok.size();
}

/// Appends the shortest decimal form that reads back to exactly `v`.
void appendFloat(std::string& out, float v);
void appendInt(std::string& out, long long v);

/// Quotes a token for an error message, cut to a readable length.
std::string shown(std::string_view tok);

}  // namespace headscan::io_detail
