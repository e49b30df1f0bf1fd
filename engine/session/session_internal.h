#pragma once
// Helpers shared by the session reader and writer; not part of the public API.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/camera.h"
#include "engine/session/session.h"

namespace headscan::session_detail {

// ---- numbers -----------------------------------------------------------------

/// Shortest text that reads back to exactly `v` (std::to_chars), so a
/// write-then-read round trip keeps every bit.
std::string formatDouble(double v);
/// Parses the whole of `text` as a finite double; false otherwise.
bool parseDouble(std::string_view text, double& out);
/// Parses the whole of `text` as a base-10 integer; false otherwise.
bool parseInt64(std::string_view text, std::int64_t& out);

// ---- line-oriented files -------------------------------------------------------

struct TextLine {
  int number = 0;          // 1-based line number, for messages
  std::string_view text;   // without the newline (and without a trailing '\r')
  bool terminated = true;  // false for a last line that has no newline (cut off)
};

/// Reads a whole file. @throws InputError naming the file when it cannot be
/// read or is not a regular file.
std::string readWholeFile(const std::filesystem::path& file);
/// Splits `content` into lines; the views point into `content`.
std::vector<TextLine> splitLines(const std::string& content);
/// Splits on `sep`, keeping empty fields.
std::vector<std::string_view> splitFields(std::string_view line, char sep);
/// Splits on runs of blanks (spaces, tabs), as TUM's text files are laid out.
std::vector<std::string_view> splitBlanks(std::string_view line);

/// Collects warnings for one file, so a file with a thousand broken lines
/// gives a handful of named lines and a count instead of a thousand messages.
class WarningCollector {
 public:
  WarningCollector(std::vector<std::string>& sink, std::string file, int maxNamed = 5)
      : sink_(sink), file_(std::move(file)), maxNamed_(maxNamed) {}
  ~WarningCollector();
  WarningCollector(const WarningCollector&) = delete;
  WarningCollector& operator=(const WarningCollector&) = delete;
  /// A problem at one line (line 0: the file as a whole).
  void add(int line, const std::string& what);

 private:
  std::vector<std::string>& sink_;
  std::string file_;
  int maxNamed_;
  int count_ = 0;
};

// ---- poses -------------------------------------------------------------------

/// "tx ty tz qx qy qz qw" (TUM order), shortest exact numbers.
std::string formatPoseTum(const Pose& pose);
/// Parses seven fields in TUM order. Returns false with `why` set when a
/// number is malformed or the quaternion is not close to unit length.
bool parsePoseTum(const std::vector<std::string_view>& fields, std::size_t first, Pose& out,
                  std::string& why);

/// Reads a frame-indexed pose file ("frame tx ty tz qx qy qz qw" lines, '#'
/// comments). Broken lines become warnings. Missing file: empty map.
std::map<int, Pose> readIndexedPoses(const std::filesystem::path& file,
                                     std::vector<std::string>& warnings);

// ---- PNG checks ----------------------------------------------------------------

/// Cheap check of a depth PNG without decoding it: signature, IHDR size and
/// type, and the IEND chunk at the very end (a file cut off while being
/// written lacks it). Returns an empty string when it looks whole, else why not.
std::string checkPngFile(const std::filesystem::path& file, int expectedWidth, int expectedHeight);

// ---- durable file operations ------------------------------------------------------

/// fsync of a directory, so that a rename or create inside it survives power loss.
void fsyncDirectory(const std::filesystem::path& dir);

// ---- manifest ------------------------------------------------------------------

SessionManifest readManifestFile(const std::filesystem::path& file);
void writeManifestFile(const std::filesystem::path& file, const SessionManifest& manifest);

// ---- reading -------------------------------------------------------------------

/// Frame files: relative paths inside the session, without "..".
bool isSafeRelativePath(std::string_view file);
/// gaps.csv stream names: non-empty, at most 32 of [A-Za-z0-9_-].
bool isGapStreamName(std::string_view name);

}  // namespace headscan::session_detail

namespace headscan {

/// Gives the readers (own format and TUM) access to Session's fields.
class SessionReaderAccess {
 public:
  static Session openHeadscan(const std::filesystem::path& dir);
  static Session openTum(const std::filesystem::path& dir);
  static void readOptionalEstimates(Session& s);
};

}  // namespace headscan
