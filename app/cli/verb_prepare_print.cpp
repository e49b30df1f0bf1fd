// headscan prepare-print MESH --printer PROFILE --out STL: scales the selected
// bust to the printer (fit with a margin by default, a height, life size or
// the paper's sf = l_vol / d_loop), repairs it into one closed shell with a
// flat base (optionally hollow with a drain hole), writes a binary STL in
// millimetres and, with --slice, slices it with PrusaSlicer. The work is
// engine/print.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "app/cli/verb.h"
#include "engine/core/error.h"
#include "engine/io/mesh_io.h"
#include "engine/io/mesh_stats.h"
#include "engine/print/export_3mf.h"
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

class PreparePrintVerb : public Verb {
 public:
  std::string name() const override { return "prepare-print"; }
  std::string summary() const override {
    return "Scale a selected bust to a printer, close it into one shell with a flat base, write "
           "STL (mm), "
           "optionally slice";
  }
  void configure(CLI::App& command) override {
    command
        .add_option("MESH", mesh_, "Selected bust (z up, as `headscan select` writes it), metres")
        ->required();
    command
        .add_option("--printer", printer_,
                    "Printer profile id (resources/printers) or a .json file")
        ->default_val("dimension-1200es");
    auto* fit =
        command.add_flag("--fit", fit_, "Fit into the build volume with --margin (the default)");
    auto* height = command.add_option("--height", height_, "Printed height in millimetres");
    auto* life = command.add_flag("--life-size", life_, "Print at 1:1");
    auto* paper = command.add_flag("--paper-scale", paper_,
                                   "The paper's rule sf = l_vol / d_loop (needs --session)");
    fit->excludes(height)->excludes(life)->excludes(paper);
    height->excludes(life)->excludes(paper);
    life->excludes(paper);
    command.add_option("--margin", margin_, "Fit: millimetres kept free at each side")
        ->default_val(10.0);
    command
        .add_option("--hollow", hollow_, "Hollow to this wall thickness in millimetres (0: solid)")
        ->default_val(0.0);
    command.add_option("--drain", drain_, "Drain hole diameter in millimetres when hollow")
        ->default_val(6.0);
    command.add_option("--resolution", resolution_, "Repair grid samples along the longest side")
        ->default_val(256);
    command.add_option("--session", session_,
                       "Session (for --paper-scale's camera loop, and to record the step)");
    command.add_option("--out", out_, "STL (or .3mf) file to write (millimetres)")->required();
    command.add_option("--slice", gcode_, "Also slice with PrusaSlicer into this G-code file");
    command.add_flag("--no-supports", noSupports_, "Slice without supports");
    command.add_option("--layer-height", layer_,
                       "Slice: layer height in mm (default: the profile's)");
  }

  int run(Console& console) override {
    const PrinterProfile printer = findPrinterProfile(printer_);
    TriangleMesh mesh = readMesh(mesh_);
    if (mesh.empty()) throw InputError(mesh_, "no triangles");
    if (!(hollow_ >= 0)) throw InputError(std::string("--hollow"), "must be >= 0 mm");
    ScaleParams sp;
    sp.margin_mm = margin_;
    if (height_ > 0) {
      sp.mode = ScaleMode::Height;
      sp.height_mm = height_;
    } else if (life_) {
      sp.mode = ScaleMode::LifeSize;
    } else if (paper_) {
      sp.mode = ScaleMode::Paper;
      if (session_.empty())
        throw InputError(std::string("--paper-scale"), "needs --session for the camera loop");
      const Session s = Session::open(session_);
      const auto& poses = s.estimatedPoses().empty() ? s.groundTruthPoses() : s.estimatedPoses();
      if (poses.empty()) throw InputError(session_, "no camera poses for the paper's scale rule");
      // d_loop in the frame of the selected mesh (z up) when the session has a selection.
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      const auto& st = s.manifest().stages;
      if (st.contains("select") && st["select"].contains("selection"))
        T = Selection::fromJson(st["select"]["selection"], session_ + " stages.select")
                .planeFromWorld();
      std::vector<Eigen::Vector3d> cams;
      for (const auto& [i, p] : poses)
        cams.push_back(T * p.translation());
      sp.loop_extent_m = loopExtent(cams);
    } else if (height_ != 0) {
      throw InputError(std::string("--height"), "must be a positive number of millimetres");
    }
    PrintableParams pp;
    pp.resolution = resolution_;
    const AxisBox b = mesh.bounds();
    Eigen::Vector3d size = b.size();
    size.z() -= pp.base_cut;
    const ScaleDecision d = chooseScale(size, printer, sp);
    if (!d.fits)
      throw InputError(std::string("--printer"), "the bust at " + d.describe() + " does not fit " +
                                                     printer.name + " (" +
                                                     mm(printer.build_volume_mm.x()) + " x " +
                                                     mm(printer.build_volume_mm.y()) + " x " +
                                                     mm(printer.build_volume_mm.z()) + " mm)");
    mesh.scale(d.factor);
    if (d.rotate_90)
      mesh.transform(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
                     Eigen::Vector3d::Zero());
    pp.base_cut *= d.factor;
    pp.wall_thickness = hollow_ / 1000.0;
    pp.drain_hole_diameter = drain_ / 1000.0;
    PrintableReport rep;
    const TriangleMesh out =
        makePrintable(mesh, pp, &rep, Progress(&console, 0.0, gcode_.empty() ? 1.0 : 0.5));
    const MeshStats st = computeMeshStats(out);
    if (!st.watertight || st.components != 1)
      throw InputError(mesh_, "the repaired bust is not one closed shell (" +
                                  std::to_string(st.components) + " pieces, " +
                                  std::to_string(st.boundary_edges) + " open edges)");
    const Eigen::Vector3d final_mm = st.bounds.size() * 1000.0;
    for (int a = 0; a < 3; ++a)
      if (final_mm[a] > printer.build_volume_mm[a] + 1e-6)
        throw InputError(std::string("--printer"),
                         "the repaired bust (" + mm(final_mm.x()) + " x " + mm(final_mm.y()) +
                             " x " + mm(final_mm.z()) + " mm) does not fit " + printer.name);
    MeshWriteOptions w;
    w.scale = 1000.0;
    w.comment = "headscan bust, mm";
    if (std::filesystem::path(out_).extension() == ".3mf")
      write3mf(out_, out, w.scale);
    else
      writeMesh(out_, out, w);
    nlohmann::json r = {{"stl", std::filesystem::absolute(out_).string()},
                        {"printer", printer.id},
                        {"scale_mode", toString(sp.mode)},
                        {"scale", d.factor},
                        {"size_mm", {final_mm.x(), final_mm.y(), final_mm.z()}},
                        {"volume_cm3", st.volume * 1e6},
                        {"triangles", st.faces},
                        {"voxel_mm", rep.voxel * 1000},
                        {"hollow_mm", hollow_},
                        {"watertight", st.watertight},
                        {"fits", true}};
    std::string slicedLine;
    if (!gcode_.empty()) {
      SliceParams sl;
      sl.supports = !noSupports_;
      sl.layer_height_mm = layer_;
      const SliceResult s =
          sliceWithPrusaSlicer(out_, printer, gcode_, sl, Progress(&console, 0.5, 1.0));
      r["gcode"] = std::filesystem::absolute(gcode_).string();
      r["layers"] = s.layers;
      r["filament_mm"] = s.filament_mm;
      r["filament_g"] = s.filament_g;
      r["print_time_s"] = s.print_time_s;
      r["print_time"] = s.print_time_text;
      slicedLine = "; sliced: " + std::to_string(s.layers) + " layers, " +
                   mm(s.filament_mm / 1000.0) + " m of filament (" + mm(s.filament_g) +
                   " g), about " + s.print_time_text;
    }
    console.finishProgress();
    if (!session_.empty()) {
      try {
        writeStageRecord(session_, "prepare-print", r);
      } catch (const InputError& e) {
        console.warn(std::string("not recorded in the session: ") + e.what());
      }
    }
    console.result(r);
    console.text("bust for " + printer.name + ": " + mm(final_mm.x()) + " x " + mm(final_mm.y()) +
                 " x " + mm(final_mm.z()) + " mm (scale " + std::to_string(d.factor) + ", " +
                 toString(sp.mode) + "), one closed shell, written to " + out_ + slicedLine);
    return 0;
  }

 private:
  std::string mesh_, printer_, session_, out_, gcode_;
  bool fit_ = false, life_ = false, paper_ = false, noSupports_ = false;
  double height_ = 0, margin_ = 10, hollow_ = 0, drain_ = 6, layer_ = 0;
  int resolution_ = 256;
};

}  // namespace

HEADSCAN_REGISTER_VERB(PreparePrintVerb);

}  // namespace headscan::cli
