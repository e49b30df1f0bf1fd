// headscan simulate: record a simulated 360-degree scan (robot, Kinect v2,
// composite sensor) of the built-in bust or a head mesh as a session with
// ground truth. The simulator is devices/sim; this file only maps options.

#include <filesystem>
#include <string>

#include "app/cli/verb.h"
#include "devices/sim/simulator.h"
#include "engine/core/error.h"

namespace headscan::cli {

namespace {

class SimulateVerb : public Verb {
 public:
  std::string name() const override { return "simulate"; }
  std::string summary() const override {
    return "Simulate a 360-degree robot scan (Kinect v2 + IMU + encoders) into a session with "
           "ground truth";
  }
  void configure(CLI::App& command) override {
    command.add_option("--scene", scene_, "table (a head on a table) or seated (a person)")
        ->default_val("table");
    command.add_option("--subject", subject_,
                       "Mesh file of the subject (PLY, OBJ, STL, OFF; +Y up); default: the "
                       "built-in procedural bust");
    command
        .add_option("--subject-up", up_,
                    "The file's up axis: y (default; front +z) or z (front +y, e.g. "
                    "mannequin.ply)")
        ->default_val("y");
    command.add_option("--subject-height", height_,
                       "Metres: the bust's chin-to-crown height (default 0.23), or a file's "
                       "full height (default 0.30)");
    command.add_option("--frames", frames_,
                       "Frames to keep, evenly spread over the loop on the 30 Hz clock "
                       "(default: every 30 Hz frame, about 4000)");
    command.add_option("--seed", seed_, "Random seed; the same seed gives the same session")
        ->default_val(1);
    command.add_option("--noise", noise_, "off (ideal sensor) or kinect2 (the published model)")
        ->default_val("kinect2");
    command.add_flag("--multipath", multipath_,
                     "Add the multipath bias in concave regions (Corti et al. 2016)");
    command.add_flag("--head-only", head_only_,
                     "The built-in bust without shoulders: head and neck on a stand, as the "
                     "paper's head model on the table");
    command.add_flag("--hair", hair_,
                     "Dark hair on the back and top of the head: a smooth cap, weak and noisy "
                     "infrared returns (the case where ICP alone drifts; docs/simulator.md)");
    command.add_option("--out", out_, "Session directory to create (must not exist or be empty)")
        ->required();
  }

  int run(Console& console) override {
    sim::SimulationOptions o;
    o.scene = sim::sceneKindFromString(scene_);
    if (!subject_.empty()) {
      if (!std::filesystem::is_regular_file(subject_))
        throw InputError(subject_, "--subject: no such file");
      o.subject_file = subject_;
    }
    if (height_ >= 0) o.subject_height_m = height_;
    if (up_ != "y" && up_ != "z")
      throw InputError(std::string("--subject-up"), "must be y or z, got '" + up_ + "'");
    if (up_ == "z" && subject_.empty())
      throw InputError(std::string("--subject-up"), "applies to a --subject file");
    o.subject_z_up = up_ == "z";
    if (frames_ < 0) throw InputError(std::string("--frames"), "must not be negative");
    o.frames = frames_;
    o.seed = seed_;
    if (noise_ == "off") {
      o.noise = sim::KinectNoiseParams::off();
    } else if (noise_ != "kinect2") {
      throw InputError(std::string("--noise"), "unknown model '" + noise_ + "' (off or kinect2)");
    }
    if (multipath_) o.noise.multipath = true;
    o.hair.enabled = hair_;
    if (head_only_) {
      if (!subject_.empty())
        throw InputError(std::string("--head-only"), "applies to the built-in bust, not --subject");
      o.bust_shoulders = false;
    }
    const sim::SimulationSummary s = sim::simulateSession(o, out_, Progress(&console));
    console.finishProgress();
    nlohmann::json r = {{"session", std::filesystem::absolute(s.session).string()},
                        {"frames", s.frames},
                        {"imu_samples", s.imu_samples},
                        {"odometry_samples", s.odometry_samples},
                        {"duration_s", s.duration_s},
                        {"loop_period_s", s.loop_period_s},
                        {"scene", scene_},
                        {"scene_triangles", s.scene_triangles},
                        {"subject_triangles", s.subject_triangles},
                        {"visible_triangles", s.visible_triangles},
                        {"seed", seed_}};
    console.result(r);
    console.text("simulated " + std::to_string(s.frames) + " frames of a " + scene_ + " scan (" +
                 std::to_string(static_cast<int>(s.duration_s)) + " s, " +
                 std::to_string(s.imu_samples) + " IMU samples) into " + s.session.string());
    return 0;
  }

 private:
  std::string scene_ = "table";
  std::string subject_;
  double height_ = -1;
  int frames_ = 0;
  std::uint64_t seed_ = 1;
  std::string noise_ = "kinect2";
  bool multipath_ = false;
  bool hair_ = false;
  bool head_only_ = false;
  std::string up_ = "y";
  std::filesystem::path out_;
};

}  // namespace

HEADSCAN_REGISTER_VERB(SimulateVerb);

}  // namespace headscan::cli
