// headscan session-info DIR: what a recorded session (or a TUM RGB-D
// sequence) holds, and what is wrong with it.

#include <algorithm>
#include <cstdio>
#include <limits>

#include "app/cli/verb.h"
#include "engine/core/error.h"
#include "engine/session/session.h"

namespace headscan::cli {

namespace {

class SessionInfoVerb : public Verb {
 public:
  std::string name() const override { return "session-info"; }
  std::string summary() const override {
    return "Describe a session directory (or a TUM RGB-D sequence): frames, samples, poses, "
           "warnings";
  }
  void configure(CLI::App& command) override {
    command.add_option("DIR", dir_, "Session directory, or a TUM RGB-D sequence directory")
        ->required();
    command.add_flag("--decode", decode_,
                     "Also decode every depth frame and report the measured depth range");
  }

  int run(Console& console) override {
    const Session s = Session::open(dir_);
    const SessionManifest& m = s.manifest();
    nlohmann::json r;
    r["directory"] = dir_;
    r["format"] = s.isTum() ? "tum-rgbd" : "headscan";
    if (!s.isTum()) r["format_version"] = m.format_version;
    r["device"] = m.device;
    r["serial"] = m.serial;
    r["frames"] = s.frameCount();
    r["width"] = m.intrinsics.width;
    r["height"] = m.intrinsics.height;
    r["intrinsics"] = {{"fx", m.intrinsics.fx},
                       {"fy", m.intrinsics.fy},
                       {"cx", m.intrinsics.cx},
                       {"cy", m.intrinsics.cy},
                       {"min_depth_m", m.intrinsics.min_depth_m},
                       {"max_depth_m", m.intrinsics.max_depth_m}};
    r["depth_units_per_metre"] = m.depth_units_per_metre;
    r["frame_rate_hz"] = m.frame_rate_hz;
    r["duration_s"] = s.durationS();
    if (s.frameCount() > 0) {
      r["first_timestamp_s"] = s.frame(0).t;
      r["last_timestamp_s"] = s.frame(s.frameCount() - 1).t;
    }
    r["imu_samples"] = s.imu().size();
    r["odometry_samples"] = s.odometry().size();
    r["has_groundtruth"] = s.hasGroundTruth();
    r["groundtruth_frames"] = s.groundTruthPoses().size();
    r["estimated_frames"] = s.estimatedPoses().size();
    r["tracking_records"] = s.tracking().size();
    r["complete"] = m.complete;
    nlohmann::json stages = nlohmann::json::array();
    for (const auto& [stage, record] : m.stages.items())
      stages.push_back(stage);
    r["stages"] = stages;
    if (s.isTum()) {
      r["missing_listed_frames"] = s.missingListedFrames().size();
      r["listed_frames"] =
          s.missingListedFrames().size() + static_cast<std::size_t>(s.frameCount());
    }

    std::vector<std::string> warnings = s.warnings();
    if (decode_) decodeFrames(s, console, r, warnings);
    r["warnings"] = warnings;

    for (const std::string& w : warnings)
      console.warn(w);
    if (console.json()) {
      console.result(r);
      return 0;
    }
    console.text("session    " + dir_ + (s.isTum() ? "  (TUM RGB-D sequence)" : ""));
    console.text("device     " + m.device + (m.serial.empty() ? "" : "  serial " + m.serial));
    if (!s.isTum()) {
      console.text("format     version " + std::to_string(m.format_version) +
                   (m.complete ? ", closed normally" : ", NOT closed normally"));
    }
    console.text("frames     " + std::to_string(s.frameCount()) + " of " +
                 std::to_string(m.intrinsics.width) + " x " + std::to_string(m.intrinsics.height) +
                 ", " + fixed(s.durationS(), 2) + " s, " + fixed(m.depth_units_per_metre, 0) +
                 " depth units per metre");
    if (s.isTum()) {
      console.text("missing    " + std::to_string(s.missingListedFrames().size()) +
                   " frames listed in depth.txt are not present");
    }
    console.text("camera     fx " + fixed(m.intrinsics.fx, 2) + "  fy " +
                 fixed(m.intrinsics.fy, 2) + "  cx " + fixed(m.intrinsics.cx, 2) + "  cy " +
                 fixed(m.intrinsics.cy, 2));
    console.text("imu        " + std::to_string(s.imu().size()) + " samples");
    console.text("odometry   " + std::to_string(s.odometry().size()) + " samples");
    console.text("poses      ground truth for " + std::to_string(s.groundTruthPoses().size()) +
                 " frames, estimated for " + std::to_string(s.estimatedPoses().size()));
    if (!stages.empty()) {
      std::string list;
      for (const auto& st : stages)
        list += (list.empty() ? "" : ", ") + st.get<std::string>();
      console.text("stages     " + list);
    }
    if (r.contains("depth_m")) {
      const auto& d = r["depth_m"];
      console.text("depth      " + fixed(d["min"].get<double>(), 3) + " to " +
                   fixed(d["max"].get<double>(), 3) + " m, " +
                   fixed(100.0 * d["valid_fraction"].get<double>(), 1) + " % of pixels measured");
    }
    console.text("warnings   " + std::to_string(warnings.size()));
    return 0;
  }

 private:
  void decodeFrames(const Session& s, Console& console, nlohmann::json& r,
                    std::vector<std::string>& warnings) const {
    double lo = std::numeric_limits<double>::infinity(), hi = 0;
    std::size_t valid = 0, total = 0;
    int failed = 0;
    for (int i = 0; i < s.frameCount(); ++i) {
      console.report(static_cast<double>(i) / s.frameCount(), "decoding frames");
      if (console.cancelled()) throw Cancelled();
      try {
        const DepthImage d = s.loadDepth(i);
        for (std::uint16_t v : d.data) {
          if (v == 0) continue;
          ++valid;
          const double m = v / d.units_per_metre;
          lo = std::min(lo, m);
          hi = std::max(hi, m);
        }
        total += d.data.size();
      } catch (const InputError& e) {
        ++failed;
        warnings.push_back(e.what());
      }
    }
    console.finishProgress();
    r["frames_undecodable"] = failed;
    r["depth_m"] = {{"min", valid ? lo : 0.0},
                    {"max", hi},
                    {"valid_fraction", total ? static_cast<double>(valid) / total : 0.0}};
  }

  std::string dir_;
  bool decode_ = false;
};

}  // namespace

HEADSCAN_REGISTER_VERB(SessionInfoVerb);

}  // namespace headscan::cli
