#pragma once
// Errors the engine throws for bad input. Every message names the file (or
// field) and says what is wrong, so a technician can act on it.

#include <filesystem>
#include <stdexcept>
#include <string>

namespace headscan {

/// Thrown when an input (file, session, field, value) is unusable.
/// `what()` is "<source>: <reason>", ready to show as one line.
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& source, const std::string& reason)
      : std::runtime_error(source + ": " + reason), source_(source), reason_(reason) {}
  InputError(const std::filesystem::path& file, const std::string& reason)
      : InputError(file.string(), reason) {}

  const std::string& source() const { return source_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string source_;
  std::string reason_;
};

/// Thrown by long work when its cancel flag was raised; not an error the
/// user needs explained, the caller just stops.
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("cancelled") {}
};

}  // namespace headscan
