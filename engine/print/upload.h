#pragma once
// Sending a file to the printer's host: OctoPrint's REST API
// (POST /api/files/local, X-Api-Key, multipart `file` with optional
// `select`/`print`), Moonraker's (POST /server/files/upload, multipart `file`,
// `root`, `print`), or SFTP to the machine beside the printer, all through
// libcurl.
//
// Targets: octoprint://host[:port][/prefix], octoprint+https://...,
// moonraker://host[:port], moonraker+https://..., sftp://user@host[:port]/dir.
// The plain forms speak HTTP (what a printer's LAN host usually serves);
// the +https forms verify the server's certificate (system store, or
// `ca_bundle` from the settings), always: there is no switch to skip it.
// SFTP verifies the host key against known_hosts, always.
//
// Secrets: the API key comes from the environment (HEADSCAN_OCTOPRINT_API_KEY,
// HEADSCAN_MOONRAKER_API_KEY) or from a settings file (JSON, see
// loadUploadCredentials); it is sent in a header only and never appears in a
// message, a log line or an exception: every message is scrubbed of it.

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "engine/core/progress.h"

namespace headscan {

enum class PrintHostKind { OctoPrint, Moonraker, Sftp };
std::string toString(PrintHostKind kind);

struct UploadTarget {
  PrintHostKind kind = PrintHostKind::OctoPrint;
  std::string base_url;  // http(s)://host:port/prefix, or sftp://user@host:port/dir/
  std::string host;      // host name or address, for credentials and messages
  int port = 0;
  std::string user;       // SFTP
  std::string directory;  // SFTP: remote directory (ends with '/')

  /// @throws InputError (source "--to") for an unknown scheme, a missing host
  /// or user (SFTP), a port outside [1, 65535], or characters that do not
  /// belong in a URL.
  static UploadTarget parse(const std::string& spec);
  /// "host:port" as the settings file keys hosts.
  std::string hostKey() const { return host + ":" + std::to_string(port); }
};

struct UploadCredentials {
  std::string api_key;                    // OctoPrint / Moonraker
  std::filesystem::path ssh_private_key;  // SFTP
  std::filesystem::path ssh_public_key;   // SFTP (default: private key + ".pub" when present)
  std::filesystem::path known_hosts;      // SFTP (default: ~/.ssh/known_hosts)
  std::filesystem::path ca_bundle;        // HTTPS: extra trusted CA certificates (PEM)
};

/// The settings file: $HEADSCAN_SETTINGS, else $XDG_CONFIG_HOME/headscan/hosts.json,
/// else ~/.config/headscan/hosts.json.
std::filesystem::path defaultUploadSettingsFile();

/// Credentials for `target`: the settings file's entry
///   {"hosts": {"<host>:<port>" or "<host>": {"api_key": "...", "ssh_key": "...",
///              "ssh_public_key": "...", "known_hosts": "...", "ca_bundle": "..."}}}
/// then the environment (HEADSCAN_OCTOPRINT_API_KEY / HEADSCAN_MOONRAKER_API_KEY,
/// HEADSCAN_SSH_KEY, HEADSCAN_SSH_KNOWN_HOSTS), which wins. A missing settings
/// file is not an error. @throws InputError (naming the file, never the key)
/// for a malformed settings file.
UploadCredentials loadUploadCredentials(
    const UploadTarget& target,
    const std::optional<std::filesystem::path>& settings = std::nullopt);

struct UploadOptions {
  bool select = false;  // OctoPrint: select the file after upload
  bool print = false;   // start printing it (OctoPrint, Moonraker)
  double connect_timeout_s = 10.0;
  double timeout_s = 600.0;  // whole transfer
  std::string remote_name;   // default: the file's name
};

struct UploadResult {
  long status = 0;          // HTTP status (201), 0 for SFTP
  std::string remote_path;  // as the host reports it, or the SFTP path
  std::string url;          // where it went (no credentials in it)
  std::size_t bytes = 0;
};

/// Why an upload failed; what() is one line for people, scrubbed of secrets.
class UploadError : public std::runtime_error {
 public:
  enum class Kind { Refused, Timeout, Resolve, Tls, HostKey, Auth, Rejected, Transfer };
  UploadError(Kind kind, long status, const std::string& message)
      : std::runtime_error(message), kind_(kind), status_(status) {}
  Kind kind() const { return kind_; }
  long status() const { return status_; }  // HTTP status when the host answered

 private:
  Kind kind_;
  long status_;
};

/// Uploads `file`. @throws InputError for a missing file, a missing API key
/// (OctoPrint needs one) or SSH key/known_hosts; UploadError when the host
/// cannot be reached, times out, refuses the key or the file (OctoPrint's
/// 400/401/403/404/409/415 and Moonraker's errors each get their own
/// message); Cancelled when progress is cancelled.
UploadResult uploadFile(const std::filesystem::path& file, const UploadTarget& target,
                        const UploadCredentials& credentials, const UploadOptions& options = {},
                        const Progress& progress = Progress());

}  // namespace headscan
