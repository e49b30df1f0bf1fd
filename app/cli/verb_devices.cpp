// headscan devices: what is attached (USB bus, OpenNI2 cameras, the Kinect v2
// through libfreenect2, the robot's board on a serial port) and whether each
// works (a depth frame arrives, the board answers), and that the simulated
// camera and robot are always there. The work is in devices/; this file
// gathers and prints.

#include <chrono>
#include <string>
#include <vector>

#include "app/cli/verb.h"
#include "devices/cameras/cameras.h"
#include "devices/recording/robots.h"
#include "devices/usb/usb_devices.h"
#include "engine/core/error.h"

namespace headscan::cli {

namespace {

/// Opens a camera and waits for one frame: what "works" means for a camera.
nlohmann::json tryCamera(const std::string& driver, const std::string& id) {
  nlohmann::json j;
  const auto start = std::chrono::steady_clock::now();
  try {
    cameras::CameraOptions o;
    o.device = id;
    o.frame_timeout_s = 3.0;
    auto cam = cameras::openCamera(driver, o);
    const auto frame = cam->next();
    if (!frame) throw InputError(driver + " " + id, "the stream ended before the first frame");
    const CameraIntrinsics in = cam->intrinsics();
    j["works"] = true;
    j["serial"] = cam->serial();
    j["width"] = in.width;
    j["height"] = in.height;
    j["frame_rate_hz"] = cam->frameRate();
    j["first_frame_s"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  } catch (const std::exception& e) {
    j["works"] = false;
    j["error"] = e.what();
  }
  return j;
}

nlohmann::json tryBoard(const std::string& port) {
  nlohmann::json j = {{"port", port}};
  try {
    auto board = recording::openRobotBoard(port);
    j["works"] = true;
    j["board"] = board->describe();
    board->stop();
  } catch (const std::exception& e) {
    j["works"] = false;
    j["error"] = e.what();
  }
  return j;
}

class DevicesVerb : public Verb {
 public:
  std::string name() const override { return "devices"; }
  std::string summary() const override {
    return "List attached depth cameras and robot boards, check that each works, and the "
           "simulated ones";
  }
  void configure(CLI::App& command) override {
    command.add_flag("--no-open", noOpen_,
                     "Only list what is attached; do not open cameras or boards");
  }

  int run(Console& console) override {
    nlohmann::json out;
    std::vector<std::string> lines;

    // USB bus.
    const usb::UsbScan scan = usb::scanUsb();
    nlohmann::json usbJson = {{"devices", nlohmann::json::array()}};
    int knownUsb = 0, usbCameras = 0, usbBoards = 0;
    for (const usb::UsbDevice& d : scan.devices) {
      usbJson["devices"].push_back({{"id", usb::formatUsbId(d.vendor, d.product)},
                                    {"bus", d.bus},
                                    {"address", d.address},
                                    {"kind", usb::toString(d.kind)},
                                    {"name", d.name}});
      if (d.kind == usb::UsbKind::Other) continue;
      ++knownUsb;
      if (d.kind == usb::UsbKind::Arduino)
        ++usbBoards;
      else
        ++usbCameras;
      lines.push_back("USB " + usb::formatUsbId(d.vendor, d.product) + " bus " +
                      std::to_string(d.bus) + " address " + std::to_string(d.address) + ": " +
                      d.name);
    }
    if (!scan.error.empty()) {
      usbJson["error"] = scan.error;
      lines.push_back("USB: cannot enumerate: " + scan.error);
    } else {
      lines.push_back("USB: " + std::to_string(scan.devices.size()) + " devices, " +
                      std::to_string(knownUsb) + " of them known depth cameras or boards");
    }
    out["usb"] = usbJson;

    // Cameras, by library.
    int workingCameras = 0, foundCameras = 0;
    nlohmann::json cams = nlohmann::json::array();
    for (const cameras::CameraListing& l :
         {cameras::listOpenNI2Cameras(), cameras::listKinect2Cameras()}) {
      nlohmann::json lj = {
          {"driver", l.driver}, {"built_in", l.built_in}, {"cameras", nlohmann::json::array()}};
      if (!l.error.empty()) lj["error"] = l.error;
      if (!l.built_in) {
        lines.push_back(l.driver + ": not built in (" + l.error + ")");
      } else if (!l.error.empty()) {
        lines.push_back(l.driver + ": " + l.error);
      } else if (l.cameras.empty()) {
        lines.push_back(l.driver + ": no camera found");
      }
      for (const cameras::CameraInfo& c : l.cameras) {
        ++foundCameras;
        nlohmann::json cj = {{"name", c.name}, {"id", c.id}, {"serial", c.serial}};
        std::string line = l.driver + ": " + c.name + " (" + c.id + ")";
        if (!noOpen_) {
          const nlohmann::json t = tryCamera(l.driver, c.id);
          cj["check"] = t;
          if (t["works"].get<bool>()) {
            ++workingCameras;
            line += ": works, " + std::to_string(t["width"].get<int>()) + " x " +
                    std::to_string(t["height"].get<int>()) + " at " +
                    fixed(t["frame_rate_hz"].get<double>(), 0) + " Hz";
          } else {
            line += ": does not work: " + t["error"].get<std::string>();
          }
        }
        lines.push_back(line);
        lj["cameras"].push_back(cj);
      }
      cams.push_back(lj);
    }
    out["cameras"] = cams;

    // The robot's board.
    nlohmann::json boards = {{"built_in", recording::serialRobotBuiltIn()},
                             {"ports", nlohmann::json::array()}};
    int workingBoards = 0;
    const std::vector<std::string> ports = recording::findRobotBoardPorts();
    if (!recording::serialRobotBuiltIn())
      lines.push_back("robot board: the serial driver is not built in");
    else if (ports.empty())
      lines.push_back("robot board: no serial port of an Arduino (/dev/ttyACM*, /dev/ttyUSB*)");
    for (const std::string& p : ports) {
      nlohmann::json pj = {{"port", p}};
      std::string line = "robot board on " + p;
      if (!noOpen_) {
        pj = tryBoard(p);
        if (pj["works"].get<bool>()) {
          ++workingBoards;
          line += ": answers: " + pj["board"].get<std::string>();
        } else {
          line += ": does not answer: " + pj["error"].get<std::string>();
        }
      }
      lines.push_back(line);
      boards["ports"].push_back(pj);
    }
    out["boards"] = boards;

    const bool cameraAttached = foundCameras > 0 || usbCameras > 0;
    const bool boardAttached = !ports.empty() || usbBoards > 0;
    out["simulated"] = {{"camera", "sim"}, {"robot", "sim"}, {"available", true}};
    out["summary"] = {{"camera_attached", cameraAttached}, {"board_attached", boardAttached},
                      {"cameras_found", foundCameras},     {"cameras_working", workingCameras},
                      {"boards_found", ports.size()},      {"boards_working", workingBoards}};
    lines.push_back(cameraAttached ? (std::to_string(foundCameras) + " depth camera(s) found, " +
                                      std::to_string(workingCameras) + " working")
                                   : "No depth camera is attached.");
    lines.push_back(boardAttached ? (std::to_string(ports.size()) + " robot board port(s), " +
                                     std::to_string(workingBoards) + " answering")
                                  : "No robot board is attached.");
    lines.push_back(
        "The simulated camera and robot are available: headscan record --camera sim --robot sim "
        "--out DIR");
    console.result(out);
    for (const std::string& l : lines)
      console.text(l);
    return 0;
  }

 private:
  bool noOpen_ = false;
};

}  // namespace

HEADSCAN_REGISTER_VERB(DevicesVerb);

}  // namespace headscan::cli
