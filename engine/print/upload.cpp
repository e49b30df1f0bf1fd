#include "engine/print/upload.h"

#include <curl/curl.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <regex>

#include "engine/core/error.h"

namespace headscan {

namespace {

InputError err(const std::string& source, const std::string& reason) {
  return InputError(source, reason);
}

// Every message passes through here: the key never leaves in a string.
std::string scrub(std::string text, const std::string& secret) {
  if (secret.size() >= 1) {
    for (std::size_t p = text.find(secret); p != std::string::npos; p = text.find(secret, p))
      text.replace(p, secret.size(), "***");
  }
  return text;
}

void curlGlobalInit() {
  static std::once_flag once;
  std::call_once(once, [] { curl_global_init(CURL_GLOBAL_DEFAULT); });
}

std::filesystem::path home() {
  const char* h = std::getenv("HOME");
  return h ? std::filesystem::path(h) : std::filesystem::path("/");
}

struct Transfer {
  std::string body;
  const Progress* progress = nullptr;
};

size_t writeBody(char* data, size_t size, size_t n, void* user) {
  auto* t = static_cast<Transfer*>(user);
  if (t->body.size() < 65536)
    t->body.append(data, std::min<size_t>(size * n, 65536 - t->body.size()));
  return size * n;
}

int onProgress(void* user, curl_off_t, curl_off_t, curl_off_t ultotal, curl_off_t ulnow) {
  auto* t = static_cast<Transfer*>(user);
  if (t->progress->cancelled()) return 1;
  if (ultotal > 0)
    t->progress->report(static_cast<double>(ulnow) / static_cast<double>(ultotal), "upload");
  return 0;
}

std::string percentEncodePath(const std::string& s) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : s) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~' || c == '/') {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

std::string serverMessage(const std::string& body) {
  try {
    const auto j = nlohmann::json::parse(body);
    if (j.is_object()) {
      if (j.contains("error")) {
        const auto& e = j["error"];
        if (e.is_string()) return e.get<std::string>();
        if (e.is_object() && e.contains("message") && e["message"].is_string())
          return e["message"].get<std::string>();
      }
      if (j.contains("message") && j["message"].is_string()) return j["message"].get<std::string>();
    }
  } catch (const nlohmann::json::exception&) {
  }
  std::string s = body.substr(0, 200);
  for (auto& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

}  // namespace

std::string toString(PrintHostKind kind) {
  switch (kind) {
    case PrintHostKind::OctoPrint:
      return "OctoPrint";
    case PrintHostKind::Moonraker:
      return "Moonraker";
    case PrintHostKind::Sftp:
      return "SFTP";
  }
  return "host";
}

UploadTarget UploadTarget::parse(const std::string& spec) {
  static const std::regex re(
      R"(^(octoprint|moonraker|sftp)(\+https)?://(([A-Za-z0-9._~-]+)@)?(\[[0-9A-Fa-f:.]+\]|[A-Za-z0-9.-]+)(:([0-9]{1,5}))?(/[A-Za-z0-9._~/-]*)?$)");
  std::smatch m;
  if (!std::regex_match(spec, m, re))
    throw err("--to", "'" + spec +
                          "' is not octoprint://host[:port], moonraker://host[:port] or "
                          "sftp://user@host[:port]/dir");
  UploadTarget t;
  const std::string scheme = m[1].str();
  const bool https = m[2].matched;
  t.user = m[4].str();
  t.host = m[5].str();
  const std::string path = m[8].matched ? m[8].str() : "";
  if (scheme == "sftp") {
    if (https) throw err("--to", "sftp does not take +https");
    if (t.user.empty()) throw err("--to", "sftp needs a user: sftp://user@host/dir");
    t.kind = PrintHostKind::Sftp;
    t.port = 22;
  } else {
    if (!t.user.empty())
      throw err("--to", "put no user in an " + scheme +
                            " address; the API key comes from the settings or environment");
    t.kind = scheme == "octoprint" ? PrintHostKind::OctoPrint : PrintHostKind::Moonraker;
    t.port = https ? 443 : (t.kind == PrintHostKind::OctoPrint ? 80 : 7125);
  }
  if (m[7].matched) {
    const int p = std::stoi(m[7].str());
    if (p < 1 || p > 65535) throw err("--to", "port " + m[7].str() + " is outside [1, 65535]");
    t.port = p;
  }
  if (t.kind == PrintHostKind::Sftp) {
    t.directory = path.empty() ? "/" : path;
    if (t.directory.back() != '/') t.directory += '/';
    // "~" is the user's home for libcurl's sftp (a path starting "/~/").
    t.base_url = "sftp://" + t.user + "@" + t.host + ":" + std::to_string(t.port) + t.directory;
  } else {
    std::string prefix = path;
    while (!prefix.empty() && prefix.back() == '/')
      prefix.pop_back();
    t.base_url = std::string(https ? "https" : "http") + "://" + t.host + ":" +
                 std::to_string(t.port) + prefix;
  }
  return t;
}

std::filesystem::path defaultUploadSettingsFile() {
  if (const char* s = std::getenv("HEADSCAN_SETTINGS"); s && *s) return s;
  if (const char* x = std::getenv("XDG_CONFIG_HOME"); x && *x)
    return std::filesystem::path(x) / "headscan" / "hosts.json";
  return home() / ".config" / "headscan" / "hosts.json";
}

UploadCredentials loadUploadCredentials(const UploadTarget& target,
                                        const std::optional<std::filesystem::path>& settings) {
  UploadCredentials c;
  const auto file = settings ? *settings : defaultUploadSettingsFile();
  std::error_code ec;
  if (std::filesystem::exists(file, ec)) {
    std::ifstream in(file);
    if (!in) throw InputError(file, "cannot read the settings file");
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception&) {
      // The parser's message quotes the text near the error, which may be a key.
      throw InputError(file, "malformed JSON");
    }
    if (!j.is_object() || (j.contains("hosts") && !j["hosts"].is_object()))
      throw InputError(file, "must be {\"hosts\": {\"host:port\": {...}}}");
    if (j.contains("hosts")) {
      const auto& hosts = j["hosts"];
      const nlohmann::json* e = nullptr;
      if (hosts.contains(target.hostKey()))
        e = &hosts[target.hostKey()];
      else if (hosts.contains(target.host))
        e = &hosts[target.host];
      if (e) {
        if (!e->is_object())
          throw InputError(file, "hosts entry for " + target.hostKey() + " must be an object");
        auto str = [&](const char* k, auto& out) {
          if (!e->contains(k)) return;
          if (!(*e)[k].is_string())
            throw InputError(file, std::string("field '") + k + "' of " + target.hostKey() +
                                       " must be a string");
          out = (*e)[k].template get<std::string>();
        };
        str("api_key", c.api_key);
        std::string p;
        str("ssh_key", p);
        if (!p.empty()) c.ssh_private_key = p;
        p.clear();
        str("ssh_public_key", p);
        if (!p.empty()) c.ssh_public_key = p;
        p.clear();
        str("known_hosts", p);
        if (!p.empty()) c.known_hosts = p;
        p.clear();
        str("ca_bundle", p);
        if (!p.empty()) c.ca_bundle = p;
      }
    }
  }
  const char* keyVar = target.kind == PrintHostKind::OctoPrint ? "HEADSCAN_OCTOPRINT_API_KEY"
                                                               : "HEADSCAN_MOONRAKER_API_KEY";
  if (const char* k = std::getenv(keyVar); k && *k) c.api_key = k;
  if (const char* k = std::getenv("HEADSCAN_SSH_KEY"); k && *k) c.ssh_private_key = k;
  if (const char* k = std::getenv("HEADSCAN_SSH_KNOWN_HOSTS"); k && *k) c.known_hosts = k;
  return c;
}

UploadResult uploadFile(const std::filesystem::path& file, const UploadTarget& target,
                        const UploadCredentials& cred, const UploadOptions& options,
                        const Progress& progress) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw InputError(file, "no such file to upload");
  const auto size = std::filesystem::file_size(file, ec);
  const std::string name =
      options.remote_name.empty() ? file.filename().string() : options.remote_name;
  if (name.empty() || name.find('/') != std::string::npos)
    throw err("--name", "the remote name must be a file name");
  const std::string& secret = cred.api_key;
  if (target.kind == PrintHostKind::OctoPrint && cred.api_key.empty())
    throw err("OctoPrint API key", "none for " + target.hostKey() +
                                       ": set HEADSCAN_OCTOPRINT_API_KEY or add it to " +
                                       defaultUploadSettingsFile().string());
  if (cred.api_key.find_first_of("\r\n") != std::string::npos)
    throw err("API key", "contains a line break");
  curlGlobalInit();
  CURL* curl = curl_easy_init();
  if (!curl) throw UploadError(UploadError::Kind::Transfer, 0, "cannot initialise libcurl");
  struct Cleanup {
    CURL* c;
    curl_mime* mime = nullptr;
    curl_slist* headers = nullptr;
    FILE* fp = nullptr;
    ~Cleanup() {
      if (mime) curl_mime_free(mime);
      if (headers) curl_slist_free_all(headers);
      if (fp) std::fclose(fp);
      curl_easy_cleanup(c);
    }
  } cleanup{curl};
  char errbuf[CURL_ERROR_SIZE] = {0};
  Transfer tr;
  tr.progress = &progress;
  curl_easy_setopt(curl, CURLOPT_ERRORBUFFER, errbuf);
  curl_easy_setopt(curl, CURLOPT_NOSIGNAL, 1L);
  curl_easy_setopt(curl, CURLOPT_CONNECTTIMEOUT_MS,
                   static_cast<long>(options.connect_timeout_s * 1000));
  curl_easy_setopt(curl, CURLOPT_TIMEOUT_MS, static_cast<long>(options.timeout_s * 1000));
  curl_easy_setopt(curl, CURLOPT_WRITEFUNCTION, writeBody);
  curl_easy_setopt(curl, CURLOPT_WRITEDATA, &tr);
  curl_easy_setopt(curl, CURLOPT_NOPROGRESS, 0L);
  curl_easy_setopt(curl, CURLOPT_XFERINFOFUNCTION, onProgress);
  curl_easy_setopt(curl, CURLOPT_XFERINFODATA, &tr);
  // Verification stays on; a CA bundle only adds trust, it never removes checks.
  curl_easy_setopt(curl, CURLOPT_SSL_VERIFYPEER, 1L);
  curl_easy_setopt(curl, CURLOPT_SSL_VERIFYHOST, 2L);
  if (!cred.ca_bundle.empty()) curl_easy_setopt(curl, CURLOPT_CAINFO, cred.ca_bundle.c_str());

  UploadResult res;
  std::string url;
  const std::string where = toString(target.kind) + " at " + target.hostKey();
  if (target.kind == PrintHostKind::Sftp) {
    std::filesystem::path key = cred.ssh_private_key;
    if (key.empty()) {
      for (const char* k : {"id_ed25519", "id_ecdsa", "id_rsa"})
        if (std::filesystem::exists(home() / ".ssh" / k, ec)) {
          key = home() / ".ssh" / k;
          break;
        }
    }
    if (key.empty() || !std::filesystem::is_regular_file(key, ec))
      throw err("SSH key", "no private key for " + target.hostKey() +
                               " (set HEADSCAN_SSH_KEY or ssh_key in the settings)");
    std::filesystem::path known =
        cred.known_hosts.empty() ? home() / ".ssh" / "known_hosts" : cred.known_hosts;
    if (!std::filesystem::is_regular_file(known, ec))
      throw err("known_hosts",
                known.string() + " does not exist: the host key of " + target.host +
                    " cannot be verified (add it with ssh-keyscan after checking its fingerprint)");
    std::filesystem::path pub = cred.ssh_public_key;
    if (pub.empty() && std::filesystem::exists(key.string() + ".pub", ec))
      pub = key.string() + ".pub";
    url = target.base_url + percentEncodePath(name);
    cleanup.fp = std::fopen(file.c_str(), "rb");
    if (!cleanup.fp) throw InputError(file, "cannot open the file");
    curl_easy_setopt(curl, CURLOPT_URL, url.c_str());
    curl_easy_setopt(curl, CURLOPT_UPLOAD, 1L);
    curl_easy_setopt(curl, CURLOPT_READDATA, cleanup.fp);
    curl_easy_setopt(curl, CURLOPT_INFILESIZE_LARGE, static_cast<curl_off_t>(size));
    curl_easy_setopt(curl, CURLOPT_SSH_AUTH_TYPES, static_cast<long>(CURLSSH_AUTH_PUBLICKEY));
    curl_easy_setopt(curl, CURLOPT_SSH_PRIVATE_KEYFILE, key.c_str());
    if (!pub.empty()) curl_easy_setopt(curl, CURLOPT_SSH_PUBLIC_KEYFILE, pub.c_str());
    curl_easy_setopt(curl, CURLOPT_SSH_KNOWNHOSTS, known.c_str());
    curl_easy_setopt(curl, CURLOPT_FTP_CREATE_MISSING_DIRS, static_cast<long>(CURLFTP_CREATE_DIR));
    res.remote_path = target.directory + name;
  } else {
    url = target.base_url +
          (target.kind == PrintHostKind::OctoPrint ? "/api/files/local" : "/server/files/upload");
    curl_easy_setopt(curl, CURLOPT_URL, url.c_str());
    cleanup.mime = curl_mime_init(curl);
    curl_mimepart* part = curl_mime_addpart(cleanup.mime);
    curl_mime_name(part, "file");
    if (curl_mime_filedata(part, file.c_str()) != CURLE_OK)
      throw InputError(file, "cannot open the file");
    curl_mime_filename(part, name.c_str());
    curl_mime_type(part, "application/octet-stream");
    auto field = [&](const char* k, const char* v) {
      curl_mimepart* p = curl_mime_addpart(cleanup.mime);
      curl_mime_name(p, k);
      curl_mime_data(p, v, CURL_ZERO_TERMINATED);
    };
    if (target.kind == PrintHostKind::OctoPrint) {
      if (options.select || options.print) field("select", "true");
      if (options.print) field("print", "true");
    } else {
      field("root", "gcodes");
      if (options.print) field("print", "true");
    }
    curl_easy_setopt(curl, CURLOPT_MIMEPOST, cleanup.mime);
    if (!cred.api_key.empty()) {
      const std::string h = "X-Api-Key: " + cred.api_key;
      cleanup.headers = curl_slist_append(cleanup.headers, h.c_str());
    }
    // No "Expect: 100-continue" round trip (some hosts' servers stall on it).
    cleanup.headers = curl_slist_append(cleanup.headers, "Expect:");
    curl_easy_setopt(curl, CURLOPT_HTTPHEADER, cleanup.headers);
  }
  res.url = url;
  const CURLcode rc = curl_easy_perform(curl);
  if (rc == CURLE_ABORTED_BY_CALLBACK && progress.cancelled()) throw Cancelled();
  if (rc != CURLE_OK) {
    const std::string detail = scrub(errbuf[0] ? errbuf : curl_easy_strerror(rc), secret);
    using K = UploadError::Kind;
    switch (rc) {
      case CURLE_COULDNT_CONNECT:
        throw UploadError(
            K::Refused, 0,
            where + ": connection refused or unreachable (is the host up and the port right?): " +
                detail);
      case CURLE_OPERATION_TIMEDOUT:
        throw UploadError(K::Timeout, 0,
                          where + ": timed out (connect limit " +
                              std::to_string(static_cast<int>(options.connect_timeout_s)) +
                              " s, transfer limit " +
                              std::to_string(static_cast<int>(options.timeout_s)) +
                              " s): " + detail);
      case CURLE_COULDNT_RESOLVE_HOST:
        throw UploadError(K::Resolve, 0, where + ": host name not found: " + detail);
      case CURLE_PEER_FAILED_VERIFICATION:
      case CURLE_SSL_CONNECT_ERROR:
      case CURLE_SSL_CERTPROBLEM:
      case CURLE_SSL_CACERT_BADFILE:
        throw UploadError(
            K::Tls, 0,
            where +
                ": TLS certificate not trusted or TLS failed (certificates are always verified): " +
                detail);
      case CURLE_LOGIN_DENIED:
        throw UploadError(
            K::Auth, 0,
            where + ": login refused for user " + target.user + " (key not authorised): " + detail);
      case CURLE_REMOTE_ACCESS_DENIED:
      case CURLE_REMOTE_FILE_NOT_FOUND:
      case CURLE_UPLOAD_FAILED:
        throw UploadError(K::Rejected, 0, where + ": the host refused the file: " + detail);
      default:
        break;
    }
    if (target.kind == PrintHostKind::Sftp &&
        (rc == CURLE_SSH || rc == CURLE_GOT_NOTHING || rc == CURLE_RECV_ERROR))
      throw UploadError(
          K::HostKey, 0,
          where + ": SSH failed (host key not in known_hosts, or key refused): " + detail);
    throw UploadError(K::Transfer, 0, where + ": upload failed: " + detail);
  }
  res.bytes = static_cast<std::size_t>(size);
  if (target.kind == PrintHostKind::Sftp) {
    progress.report(1.0, "upload");
    return res;
  }
  long status = 0;
  curl_easy_getinfo(curl, CURLINFO_RESPONSE_CODE, &status);
  res.status = status;
  const std::string msg = scrub(serverMessage(tr.body), secret);
  using K = UploadError::Kind;
  if (status == 201 || status == 200) {
    try {
      const auto j = nlohmann::json::parse(tr.body);
      if (target.kind == PrintHostKind::OctoPrint && j.contains("files") &&
          j["files"].contains("local") && j["files"]["local"].contains("path"))
        res.remote_path = j["files"]["local"]["path"].get<std::string>();
      const auto& item = j.contains("result") ? j["result"] : j;
      if (target.kind == PrintHostKind::Moonraker && item.contains("item") &&
          item["item"].contains("path"))
        res.remote_path = item["item"]["path"].get<std::string>();
    } catch (const nlohmann::json::exception&) {
    }
    if (res.remote_path.empty()) res.remote_path = name;
    res.remote_path = scrub(res.remote_path, secret);
    progress.report(1.0, "upload");
    return res;
  }
  const std::string host = toString(target.kind);
  const std::string tail = msg.empty() ? "" : " (" + host + " says: " + msg + ")";
  switch (status) {
    case 400:
      throw UploadError(
          K::Rejected, status,
          where + ": 400 Bad Request: no file, or an invalid name or location" + tail);
    case 401:
    case 403:
      throw UploadError(K::Auth, status,
                        where + ": " + std::to_string(status) + ": the API key was refused" + tail);
    case 404:
      throw UploadError(
          K::Rejected, status,
          where +
              ": 404 Not Found: no such location or API on this host (wrong address or prefix?)" +
              tail);
    case 409:
      throw UploadError(K::Rejected, status,
                        where +
                            ": 409 Conflict: the printer is busy (printing this file, or not ready "
                            "to select/print)" +
                            tail);
    case 415:
      throw UploadError(K::Rejected, status,
                        where +
                            ": 415 Unsupported Media Type: the host does not take this file type "
                            "(G-code or STL)" +
                            tail);
    default:
      throw UploadError(K::Rejected, status, where + ": HTTP " + std::to_string(status) + tail);
  }
}

}  // namespace headscan
