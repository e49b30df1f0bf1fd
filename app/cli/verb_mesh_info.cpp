// headscan mesh-info FILE: counts, size, area, volume and topology of a mesh,
// or the extent of a point cloud. Reader warnings go to stderr.

#include <cstdio>

#include "app/cli/verb.h"
#include "engine/io/mesh_io.h"
#include "engine/io/mesh_stats.h"

namespace headscan::cli {

namespace {

nlohmann::json vec(const Vec3d& v) {
  return nlohmann::json::array({v.x(), v.y(), v.z()});
}

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string triple(const Vec3d& v) {
  return num(v.x()) + "  " + num(v.y()) + "  " + num(v.z());
}

class MeshInfoVerb : public Verb {
 public:
  std::string name() const override { return "mesh-info"; }
  std::string summary() const override {
    return "Describe a mesh (ply, obj, stl, off) or point cloud (pcd, ply without faces)";
  }
  void configure(CLI::App& command) override {
    command.add_option("FILE", file_, "Mesh or point cloud file")->required();
  }

  int run(Console& console) override {
    MeshReadReport report;
    nlohmann::json r;
    r["file"] = file_;
    std::vector<std::pair<std::string, std::string>> rows;
    if (isPointCloudFile(file_)) {
      const PointCloud c = readPointCloud(file_, &report);
      const AxisBox box = c.bounds();
      r["format"] = report.format;
      r["points"] = c.points.size();
      r["normals"] = c.hasNormals();
      r["colors"] = c.hasColors();
      r["bbox_min"] = vec(box.min);
      r["bbox_max"] = vec(box.max);
      r["bbox_diagonal"] = box.diagonal();
      rows = {{"points", std::to_string(c.points.size())},
              {"normals", c.hasNormals() ? "yes" : "no"},
              {"colours", c.hasColors() ? "yes" : "no"},
              {"bbox min", triple(box.min)},
              {"bbox max", triple(box.max)},
              {"bbox diagonal", num(box.diagonal())}};
    } else {
      const TriangleMesh m = readMesh(file_, &report);
      const MeshStats s = computeMeshStats(m);
      r["format"] = report.format;
      r["vertices"] = s.vertices;
      r["faces"] = s.faces;
      r["bbox_min"] = vec(s.bounds.min);
      r["bbox_max"] = vec(s.bounds.max);
      r["bbox_diagonal"] = s.bounds.diagonal();
      r["area"] = s.area;
      r["volume"] = s.volume;
      r["components"] = s.components;
      r["boundary_edges"] = s.boundary_edges;
      r["non_manifold_edges"] = s.non_manifold_edges;
      r["non_manifold_vertices"] = s.non_manifold_vertices;
      r["degenerate_faces"] = s.degenerate_faces;
      r["inconsistent_orientation_edges"] = s.inconsistent_orientation_edges;
      r["watertight"] = s.watertight;
      r["normals"] = m.hasNormals();
      r["colors"] = m.hasColors();
      rows = {{"vertices", std::to_string(s.vertices)},
              {"faces", std::to_string(s.faces)},
              {"bbox min", triple(s.bounds.min)},
              {"bbox max", triple(s.bounds.max)},
              {"bbox size", triple(s.bounds.size())},
              {"bbox diagonal", num(s.bounds.diagonal())},
              {"area", num(s.area)},
              {"volume", num(s.volume) + (s.watertight ? "" : "  (not closed: not meaningful)")},
              {"components", std::to_string(s.components)},
              {"boundary edges", std::to_string(s.boundary_edges)},
              {"non-manifold edges", std::to_string(s.non_manifold_edges)},
              {"non-manifold vertices", std::to_string(s.non_manifold_vertices)},
              {"degenerate faces", std::to_string(s.degenerate_faces)},
              {"flipped edges", std::to_string(s.inconsistent_orientation_edges)},
              {"watertight", s.watertight ? "yes" : "no"},
              {"normals", m.hasNormals() ? "yes" : "no"},
              {"colours", m.hasColors() ? "yes" : "no"}};
    }
    r["warnings"] = report.warnings;
    for (const auto& w : report.warnings)
      console.warn(w);
    console.result(r);
    console.text(file_ + " (" + report.format + ")");
    for (const auto& [key, value] : rows) {
      char line[256];
      std::snprintf(line, sizeof line, "  %-22s %s", key.c_str(), value.c_str());
      console.text(line);
    }
    return 0;
  }

 private:
  std::string file_;
};

}  // namespace

HEADSCAN_REGISTER_VERB(MeshInfoVerb);

}  // namespace headscan::cli
