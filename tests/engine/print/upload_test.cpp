// Uploads against real servers on loopback: an HTTP server that follows
// OctoPrint's (and Moonraker's) documented upload API, and OpenSSH's sshd
// for SFTP. Every error message is checked for the API key.

#include "engine/print/upload.h"

#include <gtest/gtest.h>
#include <pwd.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include "engine/core/error.h"
#include "tests/engine/print/loopback_server.h"
#include "tests/support/test_support.h"

namespace headscan {
namespace {

using test::HttpRequest;
using test::HttpResponse;
using test::LoopbackHttpServer;

const std::string kKey = "S3CRET-0123456789abcdef-KEY";

// OctoPrint's upload endpoint, as its REST API documentation describes it.
struct FakeOctoPrint {
  bool busy = false;
  HttpRequest last;
  HttpResponse operator()(const HttpRequest& r) {
    last = r;
    if (r.path != "/api/files/local" && r.path.rfind("/api/files/", 0) == 0)
      return {404, R"({"error":"Unknown location"})"};
    if (r.path != "/api/files/local") return {404, "{}"};
    if (r.method != "POST") return {405, "{}"};
    auto key = r.headers.find("x-api-key");
    if (key == r.headers.end() || key->second != kKey)
      return {403, R"({"error":"Invalid API key"})"};
    auto file = r.parts.find("file");
    if (file == r.parts.end() || file->second.filename.empty())
      return {400, R"({"error":"No file included"})"};
    const std::string& name = file->second.filename;
    if (name.find("..") != std::string::npos) return {400, R"({"error":"Invalid path"})"};
    auto ends = [&](const std::string& s) {
      return name.size() >= s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0;
    };
    if (!ends(".gcode") && !ends(".stl"))
      return {415, R"({"error":"Could not upload the file, neither a gcode nor an stl file"})"};
    if (busy && (r.parts.count("select") || r.parts.count("print")))
      return {409, R"({"error":"Printer is already printing, cannot select a new file"})"};
    return {201, R"({"done":true,"files":{"local":{"name":")" + name +
                     R"(","origin":"local","path":")" + name + R"("}}})"};
  }
};

std::filesystem::path makeFile(const std::string& dirName, const std::string& name,
                               const std::string& content) {
  const auto dir = test::scratchDir(dirName);
  std::ofstream(dir / name, std::ios::binary) << content;
  return dir / name;
}

UploadTarget octoprintAt(int port) {
  return UploadTarget::parse("octoprint://127.0.0.1:" + std::to_string(port));
}

TEST(UploadTarget, ParsesTheThreeHostKinds) {
  const auto o = UploadTarget::parse("octoprint://printer.local");
  EXPECT_EQ(o.kind, PrintHostKind::OctoPrint);
  EXPECT_EQ(o.base_url, "http://printer.local:80");
  EXPECT_EQ(UploadTarget::parse("octoprint+https://pi:8443/octo").base_url, "https://pi:8443/octo");
  const auto m = UploadTarget::parse("moonraker://voron");
  EXPECT_EQ(m.port, 7125);
  const auto s = UploadTarget::parse("sftp://pi@10.0.0.5/home/pi/prints");
  EXPECT_EQ(s.kind, PrintHostKind::Sftp);
  EXPECT_EQ(s.user, "pi");
  EXPECT_EQ(s.directory, "/home/pi/prints/");
  for (const char* bad : {"ftp://x", "octoprint://", "sftp://host/dir", "octoprint://a:99999",
                          "octoprint://a b", "octoprint://user@host", "octoprint://host/;rm"})
    EXPECT_THROW(UploadTarget::parse(bad), InputError) << bad;
}

TEST(UploadOctoPrint, UploadsWithKeyAndMultipartFields) {
  FakeOctoPrint fake;
  LoopbackHttpServer server([&](const HttpRequest& r) { return fake(r); });
  const std::string gcode = ";LAYER_CHANGE\nG1 X10 Y10\n";
  const auto file = makeFile("octo_ok", "bust.gcode", gcode);
  UploadCredentials c;
  c.api_key = kKey;
  UploadOptions o;
  o.select = true;
  o.print = true;
  const UploadResult r = uploadFile(file, octoprintAt(server.port()), c, o);
  EXPECT_EQ(r.status, 201);
  EXPECT_EQ(r.remote_path, "bust.gcode");
  EXPECT_EQ(fake.last.parts["file"].content, gcode);
  EXPECT_EQ(fake.last.parts["file"].filename, "bust.gcode");
  EXPECT_EQ(fake.last.parts["select"].content, "true");
  EXPECT_EQ(fake.last.parts["print"].content, "true");
  EXPECT_EQ(fake.last.headers["x-api-key"], kKey);
  EXPECT_EQ(r.url.find(kKey), std::string::npos);
  // Without select/print, neither field is sent.
  uploadFile(file, octoprintAt(server.port()), c, {});
  EXPECT_EQ(fake.last.parts.count("select"), 0u);
  EXPECT_EQ(fake.last.parts.count("print"), 0u);
}

void expectUploadError(const std::function<void()>& f, UploadError::Kind kind, long status,
                       const std::string& words) {
  try {
    f();
    FAIL() << "expected UploadError";
  } catch (const UploadError& e) {
    EXPECT_EQ(e.kind(), kind) << e.what();
    EXPECT_EQ(e.status(), status) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find(kKey), std::string::npos)
        << "the key leaked: " << e.what();
    EXPECT_EQ(std::string(e.what()).find("WRONG-KEY"), std::string::npos)
        << "a key leaked: " << e.what();
  }
}

TEST(UploadOctoPrint, EachRefusalHasItsOwnMessage) {
  FakeOctoPrint fake;
  LoopbackHttpServer server([&](const HttpRequest& r) { return fake(r); });
  const auto file = makeFile("octo_err", "bust.gcode", "G1\n");
  const auto target = octoprintAt(server.port());
  UploadCredentials good;
  good.api_key = kKey;
  UploadCredentials wrong;
  wrong.api_key = "WRONG-KEY-42";
  expectUploadError([&] { uploadFile(file, target, wrong, {}); }, UploadError::Kind::Auth, 403,
                    "API key was refused");
  UploadOptions bad;
  bad.remote_name = "..bust.gcode";
  expectUploadError([&] { uploadFile(file, target, good, bad); }, UploadError::Kind::Rejected, 400,
                    "400");
  expectUploadError(
      [&] {
        uploadFile(file,
                   UploadTarget::parse("octoprint://127.0.0.1:" + std::to_string(server.port()) +
                                       "/wrong"),
                   good, {});
      },
      UploadError::Kind::Rejected, 404, "404");
  fake.busy = true;
  UploadOptions print;
  print.print = true;
  expectUploadError([&] { uploadFile(file, target, good, print); }, UploadError::Kind::Rejected,
                    409, "busy");
  fake.busy = false;
  const auto txt = makeFile("octo_txt", "notes.txt", "hello");
  expectUploadError([&] { uploadFile(txt, target, good, {}); }, UploadError::Kind::Rejected, 415,
                    "file type");
  // No key at all: refused before anything is sent.
  const int before = server.requests();
  EXPECT_THROW(uploadFile(file, target, UploadCredentials{}, {}), InputError);
  EXPECT_EQ(server.requests(), before);
}

TEST(UploadOctoPrint, RefusedConnectionAndTimeoutAreClear) {
  const auto file = makeFile("octo_net", "bust.gcode", "G1\n");
  UploadCredentials c;
  c.api_key = kKey;
  expectUploadError([&] { uploadFile(file, octoprintAt(test::unusedLoopbackPort()), c, {}); },
                    UploadError::Kind::Refused, 0, "connection refused");
  LoopbackHttpServer silent([](const HttpRequest&) { return HttpResponse{0, "", true}; });
  UploadOptions o;
  o.timeout_s = 1.0;
  const auto t0 = std::chrono::steady_clock::now();
  expectUploadError([&] { uploadFile(file, octoprintAt(silent.port()), c, o); },
                    UploadError::Kind::Timeout, 0, "timed out");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
}

TEST(UploadMoonraker, UploadsToGcodesRoot) {
  HttpRequest last;
  LoopbackHttpServer server([&](const HttpRequest& r) {
    last = r;
    if (r.path != "/server/files/upload") return HttpResponse{404, "{}"};
    return HttpResponse{
        201, R"({"result":{"item":{"path":"bust.gcode","root":"gcodes"},"print_started":true}})"};
  });
  const auto file = makeFile("moon_ok", "bust.gcode", "G1 X1\n");
  UploadOptions o;
  o.print = true;
  UploadCredentials c;  // Moonraker often runs without a key
  const UploadResult r = uploadFile(
      file, UploadTarget::parse("moonraker://127.0.0.1:" + std::to_string(server.port())), c, o);
  EXPECT_EQ(r.status, 201);
  EXPECT_EQ(r.remote_path, "bust.gcode");
  EXPECT_EQ(last.parts["root"].content, "gcodes");
  EXPECT_EQ(last.parts["print"].content, "true");
  EXPECT_EQ(last.parts["file"].content, "G1 X1\n");
  EXPECT_EQ(last.headers.count("x-api-key"), 0u);
}

TEST(UploadCredentials, SettingsFileThenEnvironmentAndNoLeak) {
  const auto dir = test::scratchDir("upload_settings");
  const auto target = UploadTarget::parse("octoprint://127.0.0.1:5000");
  std::ofstream(dir / "hosts.json")
      << R"({"hosts":{"127.0.0.1:5000":{"api_key":")" << kKey << R"("}}})";
  ::unsetenv("HEADSCAN_OCTOPRINT_API_KEY");
  EXPECT_EQ(loadUploadCredentials(target, dir / "hosts.json").api_key, kKey);
  ::setenv("HEADSCAN_OCTOPRINT_API_KEY", "from-env", 1);
  EXPECT_EQ(loadUploadCredentials(target, dir / "hosts.json").api_key, "from-env");
  ::unsetenv("HEADSCAN_OCTOPRINT_API_KEY");
  EXPECT_TRUE(loadUploadCredentials(target, dir / "missing.json").api_key.empty());
  std::ofstream(dir / "broken.json")
      << R"({"hosts":{"127.0.0.1:5000":{"api_key":")" << kKey << R"(" )";
  try {
    loadUploadCredentials(target, dir / "broken.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.json"), std::string::npos);
    EXPECT_EQ(std::string(e.what()).find(kKey), std::string::npos) << e.what();
  }
}

// ---------------------------------------------------------------- SFTP

struct Sshd {
  pid_t pid = -1;
  int port = 0;
  std::filesystem::path dir;
  std::string why_not;
  ~Sshd() {
    if (pid > 0) {
      ::kill(pid, SIGTERM);
      ::waitpid(pid, nullptr, 0);
    }
  }
};

int sh(const std::string& cmd) {
  return std::system(cmd.c_str());
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void startSshd(Sshd& s) {
  s.dir = test::scratchDir("sftp");
  const auto d = s.dir.string();
  if (!std::filesystem::exists("/usr/sbin/sshd")) {
    s.why_not = "/usr/sbin/sshd not installed";
    return;
  }
  if (sh("ssh-keygen -q -t ecdsa -N '' -f '" + d +
         "/host_key' && ssh-keygen -q -t ecdsa -N '' -f '" + d + "/user_key'") != 0) {
    s.why_not = "ssh-keygen failed";
    return;
  }
  std::filesystem::copy_file(s.dir / "user_key.pub", s.dir / "authorized_keys");
  const passwd* pw = ::getpwuid(::getuid());
  s.port = test::unusedLoopbackPort();
  std::ofstream(s.dir / "sshd_config")
      << "Port " << s.port << "\nListenAddress 127.0.0.1\nHostKey " << d
      << "/host_key\nAuthorizedKeysFile " << d << "/authorized_keys\n"
      << "PidFile " << d << "/sshd.pid\nStrictModes no\nUsePAM no\n"
      << "PasswordAuthentication no\nKbdInteractiveAuthentication no\n"
      << "PubkeyAuthentication yes\nPermitRootLogin prohibit-password\n"
      << "AllowUsers " << pw->pw_name << "\nSubsystem sftp internal-sftp\n";
  // sshd refuses to start without its privilege-separation directory.
  std::error_code ec;
  std::filesystem::create_directories("/run/sshd", ec);
  s.pid = ::fork();
  if (s.pid == 0) {
    const std::string log = d + "/sshd.log";
    std::freopen(log.c_str(), "w", stderr);
    ::execl("/usr/sbin/sshd", "/usr/sbin/sshd", "-D", "-e", "-f", (d + "/sshd_config").c_str(),
            nullptr);
    _exit(127);
  }
  // Wait until it listens (or died).
  for (int i = 0; i < 100; ++i) {
    int status = 0;
    if (::waitpid(s.pid, &status, WNOHANG) == s.pid) {
      s.pid = -1;
      s.why_not = "sshd exited: " + slurp(s.dir / "sshd.log");
      return;
    }
    if (sh("bash -c 'exec 3<>/dev/tcp/127.0.0.1/" + std::to_string(s.port) + "' 2>/dev/null") == 0)
      break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const std::string hostPub = slurp(s.dir / "host_key.pub");
  std::ofstream(s.dir / "known_hosts") << "[127.0.0.1]:" << s.port << " " << hostPub;
  std::ofstream(s.dir / "other_known_hosts")
      << "[127.0.0.1]:" << s.port << " " << slurp(s.dir / "user_key.pub");
}

TEST(UploadSftp, UploadsToOpenSshOnLoopbackAndChecksTheHostKey) {
  Sshd sshd;
  startSshd(sshd);
  if (sshd.pid <= 0) GTEST_SKIP() << "sshd cannot run here: " << sshd.why_not;
  const passwd* pw = ::getpwuid(::getuid());
  const auto file = makeFile("sftp_src", "bust.gcode", std::string(200000, 'G'));
  const auto remote = sshd.dir / "remote" / "prints";
  const auto target = UploadTarget::parse("sftp://" + std::string(pw->pw_name) + "@127.0.0.1:" +
                                          std::to_string(sshd.port) + remote.string());
  UploadCredentials c;
  c.ssh_private_key = sshd.dir / "user_key";
  c.known_hosts = sshd.dir / "known_hosts";
  const UploadResult r = uploadFile(file, target, c, {});
  EXPECT_EQ(r.remote_path, remote.string() + "/bust.gcode");
  EXPECT_EQ(slurp(remote / "bust.gcode"), std::string(200000, 'G'));

  // A host key that does not match known_hosts: refused.
  UploadCredentials spoof = c;
  spoof.known_hosts = sshd.dir / "other_known_hosts";
  EXPECT_THROW(uploadFile(file, target, spoof, {}), UploadError);
  // A key the server does not know: refused.
  sh("ssh-keygen -q -t ecdsa -N '' -f '" + (sshd.dir / "stranger").string() + "'");
  UploadCredentials stranger = c;
  stranger.ssh_private_key = sshd.dir / "stranger";
  try {
    UploadOptions o;
    o.remote_name = "second.gcode";
    uploadFile(file, target, stranger, o);
    FAIL();
  } catch (const UploadError& e) {
    EXPECT_FALSE(std::filesystem::exists(remote / "second.gcode"));
  }
  // No known_hosts at all: refused before connecting.
  UploadCredentials none = c;
  none.known_hosts = sshd.dir / "absent";
  EXPECT_THROW(uploadFile(file, target, none, {}), InputError);
}

}  // namespace
}  // namespace headscan
