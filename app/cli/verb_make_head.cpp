// headscan make-head --out FILE: writes the built-in procedural bust (the
// default subject, and the ground truth of simulated scans) and describes it.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "app/cli/verb.h"
#include "engine/core/error.h"
#include "engine/io/mesh_io.h"
#include "engine/io/mesh_stats.h"
#include "engine/subject/procedural_bust.h"

namespace headscan::cli {

namespace {

std::string lowerExtension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  for (char& c : ext)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

std::string millimetres(double metres) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", 1000.0 * metres);
  return buf;
}

class MakeHeadVerb : public Verb {
 public:
  std::string name() const override { return "make-head"; }
  std::string summary() const override {
    return "Write the built-in procedural head-and-shoulders bust (the default subject)";
  }
  void configure(CLI::App& command) override {
    command.add_option("--out,-o", out_, "Output mesh: .ply, .stl, .obj or .off")->required();
    command.add_option("--seed", params_.seed, "Variation of proportions; 0 is the reference")
        ->capture_default_str();
    command.add_option("--height", params_.head_height_m, "Chin to crown, metres")
        ->capture_default_str();
    command
        .add_option("--voxel", params_.voxel_m,
                    "Meshing resolution, metres (smaller gives more triangles)")
        ->capture_default_str();
    command.add_flag("--no-shoulders", noShoulders_, "Head and neck only");
    command.add_flag("--mm", millimetres_,
                     "Write positions in millimetres (STL always is, for printers)");
  }

  int run(Console& console) override {
    if (!(params_.head_height_m > 0.0) || !std::isfinite(params_.head_height_m))
      throw InputError(std::string("--height"), "must be a positive number of metres");
    if (!(params_.voxel_m > 0.0) || !std::isfinite(params_.voxel_m))
      throw InputError(std::string("--voxel"), "must be a positive number of metres");
    // A voxel above a tenth of the head cannot show a face; far below a
    // tenth of a millimetre the grid would not fit in memory.
    if (params_.voxel_m > 0.1 * params_.head_height_m)
      throw InputError(std::string("--voxel"), "must be at most a tenth of --height");
    params_.shoulders = !noShoulders_;
    const std::filesystem::path out(out_);
    const std::string ext = lowerExtension(out);
    if (ext != ".ply" && ext != ".stl" && ext != ".obj" && ext != ".off")
      throw InputError(out, "unknown mesh format '" + ext + "' (use .ply, .stl, .obj or .off)");

    console.info("making the procedural bust (seed " + std::to_string(params_.seed) + ")");
    const TriangleMesh mesh = makeProceduralBust(params_, Progress(&console));
    console.finishProgress();
    const bool mm = millimetres_ || ext == ".stl";
    MeshWriteOptions options;
    options.scale = mm ? 1000.0 : 1.0;
    options.comment = "headscan procedural bust, seed " + std::to_string(params_.seed) +
                      (mm ? ", millimetres" : ", metres");
    writeMesh(out, mesh, options);

    const MeshStats stats = computeMeshStats(mesh);
    const Eigen::Vector3d size = stats.bounds.size();
    nlohmann::json r;
    r["file"] = out.string();
    r["units"] = mm ? "mm" : "m";
    r["vertices"] = stats.vertices;
    r["faces"] = stats.faces;
    r["height_m"] = params_.head_height_m;
    r["seed"] = params_.seed;
    r["voxel_m"] = params_.voxel_m;
    r["shoulders"] = params_.shoulders;
    r["size_mm"] = {1000.0 * size.x(), 1000.0 * size.y(), 1000.0 * size.z()};
    r["area_m2"] = stats.area;
    r["volume_m3"] = stats.volume;
    r["components"] = stats.components;
    r["boundary_edges"] = stats.boundary_edges;
    r["non_manifold_edges"] = stats.non_manifold_edges;
    r["watertight"] = stats.watertight;
    if (console.json()) {
      console.result(r);
    } else {
      console.text("wrote " + out.string() + " (" + (mm ? "millimetres" : "metres") + ")");
      console.text("  vertices: " + std::to_string(stats.vertices) +
                   ", faces: " + std::to_string(stats.faces));
      console.text("  size: " + millimetres(size.x()) + " x " + millimetres(size.y()) + " x " +
                   millimetres(size.z()) + " mm (width x depth x height)");
      console.text("  chin to crown: " + millimetres(params_.head_height_m) + " mm, seed " +
                   std::to_string(params_.seed) + (params_.shoulders ? "" : ", no shoulders"));
      console.text(std::string("  watertight: ") + (stats.watertight ? "yes" : "no") +
                   ", components: " + std::to_string(stats.components));
    }
    return 0;
  }

 private:
  std::string out_;
  BustParams params_;
  bool noShoulders_ = false;
  bool millimetres_ = false;
};

}  // namespace

HEADSCAN_REGISTER_VERB(MakeHeadVerb);

}  // namespace headscan::cli
