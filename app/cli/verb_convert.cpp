// headscan convert IN OUT: any readable mesh to any writable format (by OUT's
// extension), a point cloud to PLY; --scale multiplies positions (1000 turns
// metres into the millimetres of a print file).

#include "app/cli/verb.h"
#include "engine/core/error.h"
#include "engine/io/mesh_io.h"

namespace headscan::cli {

namespace {

class ConvertVerb : public Verb {
 public:
  std::string name() const override { return "convert"; }
  std::string summary() const override {
    return "Convert a mesh (ply, obj, stl, off) to ply/stl/obj/off, or a point cloud to ply";
  }
  void configure(CLI::App& command) override {
    command.add_option("IN", in_, "Input mesh or point cloud")->required();
    command.add_option("OUT", out_, "Output file; its extension picks the format")->required();
    command
        .add_option("--scale", scale_, "Multiply positions by this (1000: metres to millimetres)")
        ->check(CLI::NonNegativeNumber);
    command.add_flag("--ascii", ascii_, "Write PLY or STL as text instead of binary");
  }

  int run(Console& console) override {
    if (!(scale_ > 0.0)) throw InputError(std::string("--scale"), "must be greater than zero");
    MeshWriteOptions options;
    options.scale = scale_;
    options.binary = !ascii_;
    options.comment = "converted from " + std::filesystem::path(in_).filename().string();
    MeshReadReport report;
    nlohmann::json r;
    r["input"] = in_;
    r["output"] = out_;
    r["scale"] = scale_;
    if (isPointCloudFile(in_)) {
      const PointCloud c = readPointCloud(in_, &report);
      for (const auto& w : report.warnings)
        console.warn(w);
      writePointCloud(out_, c, options);
      r["points"] = c.points.size();
    } else {
      const TriangleMesh m = readMesh(in_, &report);
      for (const auto& w : report.warnings)
        console.warn(w);
      writeMesh(out_, m, options);
      r["vertices"] = m.vertices.size();
      r["faces"] = m.faces.size();
    }
    r["warnings"] = report.warnings;
    console.result(r);
    console.text("wrote " + out_);
    return 0;
  }

 private:
  std::string in_;
  std::string out_;
  double scale_ = 1.0;
  bool ascii_ = false;
};

}  // namespace

HEADSCAN_REGISTER_VERB(ConvertVerb);

}  // namespace headscan::cli
