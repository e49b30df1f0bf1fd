// headscan run SESSION --printer PROFILE --out DIR: the whole chain from a
// recorded session to a sliced, ready print: reconstruct (engine/fusion),
// select (engine/selection), prepare (engine/print) and slice (PrusaSlicer
// when installed). Writes reconstruction.ply, bust.ply, bust.stl and
// bust.gcode into DIR and prints the size and the print time.

#include <cstdio>
#include <filesystem>
#include <string>

#include "app/cli/verb.h"
#include "engine/core/error.h"
#include "engine/fusion/reconstruction.h"
#include "engine/io/mesh_io.h"
#include "engine/io/mesh_stats.h"
#include "engine/print/printable.h"
#include "engine/print/printer_profile.h"
#include "engine/print/slicer.h"
#include "engine/selection/selection.h"
#include "engine/session/session.h"

namespace headscan::cli {

namespace {

std::string mm(double v) {
  return fixed(v, 1);
}

class RunVerb : public Verb {
 public:
  std::string name() const override { return "run"; }
  std::string summary() const override {
    return "Session to sliced print: reconstruct, select, close and scale the bust, slice";
  }
  void configure(CLI::App& command) override {
    command.add_option("SESSION", session_, "Session directory")->required();
    command.add_option("--printer", printer_, "Printer profile id or .json file")
        ->default_val("dimension-1200es");
    command
        .add_option("--out", out_, "Folder for reconstruction.ply, bust.ply, bust.stl, bust.gcode")
        ->required();
    command.add_option("--mode", mode_,
                       "table or seated (default: the simulated scene's kind, else table)");
    command.add_option("--height", height_,
                       "Printed height in millimetres (default: fit the printer)");
    command.add_option("--hollow", hollow_, "Wall thickness in millimetres (0: solid)")
        ->default_val(0.0);
    command.add_flag("--no-slice", noSlice_, "Stop at the STL");
    command.add_option("--frames", frames_, "Fuse only the first N frames (default: all)");
    command.add_option("--voxel", voxel_, "Reconstruction voxel, metres (default 0.002)");
    command.add_option("--size", size_,
                       "Side of the reconstruction volume, metres (default 0.512)");
    command.add_option("--resolution", resolution_,
                       "Samples along the bust's longest side for the repair (default 256)");
  }

  int run(Console& console) override {
    if (frames_ < 0 || voxel_ < 0 || size_ < 0)
      throw InputError(std::string("--frames/--voxel/--size"), "must not be negative");
    const PrinterProfile printer = findPrinterProfile(printer_);
    std::filesystem::create_directories(out_);
    const Session session = Session::open(session_);
    std::string mode = mode_;
    if (mode.empty()) {
      const auto& sc = session.manifest().scene;
      mode = sc.is_object() && sc.contains("kind") && sc["kind"].is_string()
                 ? sc["kind"].get<std::string>()
                 : "table";
    }
    const SelectionMode smode = selectionModeFromString(mode);
    fusion::ReconstructionOptions ro;
    ro.max_frames = frames_;
    ro.voxel_size_m = voxel_ > 0 ? voxel_ : 0.002;
    // The default 0.512 m volume: Algorithm 1 finds the table in the
    // session's own depth frames beside the mesh (sessionFramePoints), and
    // placeVolume lowers the volume onto the table of a table scan.
    ro.size_m = size_ > 0 ? size_ : 0.512;
    const auto rec = fusion::reconstructSession(session, ro, Progress(&console, 0.0, 0.6));
    const auto recFile = std::filesystem::path(out_) / "reconstruction.ply";
    writeMesh(recFile, rec.mesh);
    writeEstimatedPoses(session_, rec.poses);
    std::vector<Pose> poses;
    for (const auto& [i, p] : rec.poses)
      poses.push_back(p);
    SelectionParams sp;
    std::vector<Vec3f> frame_points;
    if (smode == SelectionMode::Table) frame_points = sessionFramePoints(session, rec.poses);
    const Selection sel =
        selectOnMesh(rec.mesh, poses, smode, sp, Progress(&console, 0.6, 0.65), frame_points);
    CropReport crop;
    TriangleMesh bust = cropMesh(rec.mesh, sel, sp, true, &crop);
    writeMesh(std::filesystem::path(out_) / "bust.ply", bust);
    writeStageRecord(session_, "select",
                     makeSelectionRecord(sp, sel, {{"faces", crop.faces_kept}}));
    ScaleParams scale;
    if (height_ > 0) {
      scale.mode = ScaleMode::Height;
      scale.height_mm = height_;
    }
    PrintableParams pp;
    pp.resolution = resolution_;
    Eigen::Vector3d size = bust.bounds().size();
    size.z() -= pp.base_cut;
    const ScaleDecision d = chooseScale(size, printer, scale);
    if (!d.fits)
      throw InputError(std::string("--height"),
                       "the bust at " + d.describe() + " does not fit " + printer.name);
    bust.scale(d.factor);
    if (d.rotate_90)
      bust.transform(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
                     Eigen::Vector3d::Zero());
    pp.base_cut *= d.factor;
    pp.wall_thickness = hollow_ / 1000.0;
    const TriangleMesh printable = makePrintable(bust, pp, nullptr, Progress(&console, 0.65, 0.75));
    const MeshStats st = computeMeshStats(printable);
    const auto stl = std::filesystem::path(out_) / "bust.stl";
    MeshWriteOptions w;
    w.scale = 1000.0;
    writeMesh(stl, printable, w);
    const Eigen::Vector3d size_mm = st.bounds.size() * 1000.0;
    nlohmann::json r = {{"reconstruction", recFile.string()},
                        {"stl", stl.string()},
                        {"printer", printer.id},
                        {"mode", mode},
                        {"size_mm", {size_mm.x(), size_mm.y(), size_mm.z()}},
                        {"scale", d.factor},
                        {"watertight", st.watertight},
                        {"lost_frames", rec.lost_frames}};
    std::string sliced;
    if (!noSlice_ && slicerAvailable()) {
      const auto gcode = std::filesystem::path(out_) / "bust.gcode";
      const SliceResult s =
          sliceWithPrusaSlicer(stl, printer, gcode, {}, Progress(&console, 0.75, 1.0));
      r["gcode"] = gcode.string();
      r["layers"] = s.layers;
      r["filament_g"] = s.filament_g;
      r["print_time_s"] = s.print_time_s;
      r["print_time"] = s.print_time_text;
      sliced =
          ", " + std::to_string(s.layers) + " layers, about " + s.print_time_text + " to print";
    } else if (!noSlice_) {
      console.warn("prusa-slicer is not installed: stopped at the STL");
    }
    console.finishProgress();
    writeStageRecord(session_, "run", r);
    console.result(r);
    console.text("bust for " + printer.name + ": " + mm(size_mm.x()) + " x " + mm(size_mm.y()) +
                 " x " + mm(size_mm.z()) + " mm" + sliced + " (" + out_ + ")");
    return 0;
  }

 private:
  std::string session_, printer_, out_, mode_;
  double height_ = 0, hollow_ = 0, voxel_ = 0, size_ = 0;
  int frames_ = 0, resolution_ = 256;
  bool noSlice_ = false;
};

}  // namespace

HEADSCAN_REGISTER_VERB(RunVerb);

}  // namespace headscan::cli
