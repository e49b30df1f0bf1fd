// headscan print FILE --to octoprint://host|moonraker://host|sftp://user@host/dir:
// sends a sliced (or STL) file to the printer's host. API keys come from the
// settings file or the environment and are never printed. The work is
// engine/print/upload.

#include <filesystem>
#include <optional>
#include <string>

#include "app/cli/verb.h"
#include "engine/core/error.h"
#include "engine/print/upload.h"

namespace headscan::cli {

namespace {

class PrintVerb : public Verb {
 public:
  std::string name() const override { return "print"; }
  std::string summary() const override {
    return "Send a G-code or STL file to OctoPrint, Moonraker or an SFTP host";
  }
  void configure(CLI::App& command) override {
    command.add_option("FILE", file_, "File to send (.gcode, .stl)")->required();
    command
        .add_option("--to", to_,
                    "octoprint[+https]://host[:port], moonraker[+https]://host[:port] or "
                    "sftp://user@host[:port]/dir")
        ->required();
    command.add_flag("--select", select_, "OctoPrint: select the file once uploaded");
    command.add_flag("--start", start_, "Start printing it once uploaded");
    command.add_option("--name", name_, "Name on the host (default: the file's name)");
    command.add_option("--settings", settings_,
                       "Settings file with hosts' keys (default ~/.config/headscan/hosts.json)");
    command.add_option("--timeout", timeout_, "Seconds for the whole transfer")->default_val(600.0);
    command.add_option("--connect-timeout", connectTimeout_, "Seconds to connect")
        ->default_val(10.0);
  }

  int run(Console& console) override {
    const UploadTarget target = UploadTarget::parse(to_);
    const UploadCredentials cred = loadUploadCredentials(
        target, settings_.empty() ? std::nullopt : std::optional<std::filesystem::path>(settings_));
    UploadOptions o;
    o.select = select_;
    o.print = start_;
    o.remote_name = name_;
    if (!(timeout_ > 0) || !(connectTimeout_ > 0))
      throw InputError(std::string("--timeout"), "must be > 0 s");
    o.timeout_s = timeout_;
    o.connect_timeout_s = connectTimeout_;
    UploadResult r;
    try {
      r = uploadFile(file_, target, cred, o, Progress(&console));
    } catch (const UploadError& e) {
      console.finishProgress();
      throw InputError(std::string("--to"), e.what());
    }
    console.finishProgress();
    console.result({{"host", toString(target.kind)},
                    {"url", r.url},
                    {"status", r.status},
                    {"remote_path", r.remote_path},
                    {"bytes", r.bytes},
                    {"started", start_}});
    console.text("sent " + std::to_string(r.bytes) + " bytes to " + toString(target.kind) + " at " +
                 target.hostKey() + " as " + r.remote_path + (start_ ? " (printing)" : ""));
    return 0;
  }

 private:
  std::string file_, to_, name_, settings_;
  bool select_ = false, start_ = false;
  double timeout_ = 600, connectTimeout_ = 10;
};

}  // namespace

HEADSCAN_REGISTER_VERB(PrintVerb);

}  // namespace headscan::cli
