// seen_count: how often the frames of a simulated session measured each face
// of its subject, and what the accuracy metric gives when "seen" asks for
// more than one clean pixel.
//
//   seen_count --session DIR --mesh MESH [--subject FILE [--subject-up z]]
//              [--hair] [--head-only] [--frames N] [--seed S] [--worst-mm D]
//
// The simulator's options are given as `headscan simulate` was given them
// (the built-in bust by default; --subject scales to 0.23 m). The session's
// frames are rendered again (the simulator is deterministic) and every clean
// measurement of a subject face counted (countCleanlySeenFaces: the rule of
// visible.ply), with the frames that made them and the smallest incidence.
// The faces measured at least once must be visible.ply's faces, or the
// options were not the session's and the tool stops.
//
// MESH is a reconstruction of the session: its poses (estimated/poses.txt)
// and its parameters (the volume as placed) are read from DIR, as
// `reconstruct` leaves them there (the stage record in manifest.json), or
// from DIR/reconstruct.json when DIR is a copy whose estimated/ is a
// `reconstruct --poses-out` folder's. The metric
// (fusion::surfaceAccuracy) is then printed for visible.ply and for the
// subsets "measured in >= k frames", "by >= k pixels" and "at an incidence
// under a degrees"; and every seen face above the support with a corner
// more than --worst-mm (default 6) from the reconstruction, with its counts.
// Load-independent; about 20 s a session of 300 frames.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "devices/sim/simulator.h"
#include "engine/compare/distance.h"
#include "engine/core/error.h"
#include "engine/fusion/fusion_params.h"
#include "engine/fusion/reconstruction.h"
#include "engine/io/mesh_io.h"
#include "engine/session/session.h"

namespace fs = std::filesystem;
using namespace headscan;

namespace {

// Per subject face: clean pixels, frames with at least one, the smallest
// incidence (degrees) among those frames.
struct FaceCounts {
  std::vector<int> pixels, frames;
  std::vector<float> best_incidence_deg;
};

FaceCounts countMeasurements(const sim::ScanSimulation& run) {
  const TriangleMesh& subject = run.scene().subject();
  const std::size_t n = subject.faces.size();
  FaceCounts c{std::vector<int>(n, 0), std::vector<int>(n, 0), std::vector<float>(n, 90.f)};
  std::vector<int> frame(n, 0);
  std::vector<Eigen::Vector3d> centre(n), normal(n);
  for (std::size_t f = 0; f < n; ++f) {
    const Eigen::Vector3d p0 = subject.vertices[subject.faces[f][0]].cast<double>();
    const Eigen::Vector3d p1 = subject.vertices[subject.faces[f][1]].cast<double>();
    const Eigen::Vector3d p2 = subject.vertices[subject.faces[f][2]].cast<double>();
    centre[f] = (p0 + p1 + p2) / 3;
    normal[f] = (p1 - p0).cross(p2 - p0).normalized();
  }
  sim::RenderBuffers b;
  for (int i = 0; i < run.frameCount(); ++i) {
    run.renderFrame(i, b);
    std::fill(frame.begin(), frame.end(), 0);
    sim::countCleanlySeenFaces(b, 0, frame);
    const Eigen::Vector3d eye = run.cameraPose(run.frameTime(i)).translation();
    for (std::size_t f = 0; f < n; ++f) {
      if (frame[f] == 0) continue;
      c.pixels[f] += frame[f];
      ++c.frames[f];
      const Eigen::Vector3d ray = (centre[f] - eye).normalized();
      const double deg = std::acos(std::min(1.0, std::abs(normal[f].dot(ray)))) * 180 / M_PI;
      c.best_incidence_deg[f] = std::min(c.best_incidence_deg[f], static_cast<float>(deg));
    }
    if ((i + 1) % 50 == 0 || i + 1 == run.frameCount())
      std::fprintf(stderr, "rendered %d of %d frames\n", i + 1, run.frameCount());
  }
  return c;
}

// A command-line number, at least `least`, or an error naming the option.
double number(const std::string& option, const std::string& text, double least) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v) || v < least)
    throw InputError(option, "'" + text + "' is not a number of at least " +
                                 std::to_string(static_cast<int>(least)));
  return v;
}

// The parameters of the reconstruction whose poses the session holds, its
// volume as placed: the record `reconstruct --poses-out DIR` writes beside
// estimated/ (DIR/reconstruct.json), else the stage record a reconstruct
// into the session leaves in manifest.json.
fusion::FusionParams reconstructParams(const Session& s) {
  const fs::path file = s.directory() / "reconstruct.json";
  nlohmann::json params;
  std::string source;
  if (fs::exists(file)) {
    std::ifstream in(file);
    const nlohmann::json record = nlohmann::json::parse(in, nullptr, false);
    if (record.is_discarded() || !record.is_object() || !record.contains("params"))
      throw InputError(file, "not a reconstruct record (no \"params\")");
    params = record["params"];
    source = file.string();
  } else {
    const nlohmann::json& stages = s.manifest().stages;
    if (!stages.is_object() || !stages.contains("reconstruct") ||
        !stages["reconstruct"].contains("params"))
      throw InputError(s.directory() / "manifest.json",
                       "no reconstruct stage record, and no reconstruct.json beside it");
    params = stages["reconstruct"]["params"];
    source = (s.directory() / "manifest.json").string();
  }
  fusion::FusionParams p = fusion::FusionParams::fromJson(params, source);
  if (!p.volume.origin_m.allFinite())
    throw InputError(source, "the recorded volume has no origin (it was never placed)");
  return p;
}

template <class Keep>
std::vector<std::uint8_t> facesWhere(std::size_t n, Keep keep) {
  std::vector<std::uint8_t> k(n, 0);
  for (std::size_t f = 0; f < n; ++f)
    k[f] = keep(f) ? 1 : 0;
  return k;
}

}  // namespace

int main(int argc, char** argv) try {
  sim::SimulationOptions so;
  so.frames = 300;
  so.seed = 1;
  fs::path session, mesh;
  double worst_mm = 6.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw InputError(a, "needs a value");
      return argv[++i];
    };
    if (a == "--subject") {
      so.subject_file = value();
      so.subject_height_m = 0.23;
    } else if (a == "--subject-up") {
      const std::string up = value();
      if (up != "y" && up != "z") throw InputError(a, "is y or z, not '" + up + "'");
      so.subject_z_up = up == "z";
    } else if (a == "--hair") {
      so.hair.enabled = true;
    } else if (a == "--head-only") {
      so.bust_shoulders = false;
    } else if (a == "--frames") {
      so.frames = static_cast<int>(number(a, value(), 1));
    } else if (a == "--seed") {
      so.seed = static_cast<std::uint64_t>(number(a, value(), 0));
    } else if (a == "--session") {
      session = value();
    } else if (a == "--mesh") {
      mesh = value();
    } else if (a == "--worst-mm") {
      worst_mm = number(a, value(), 0);
    } else {
      throw InputError(a, "unknown option (see the comment at the top of seen_count.cpp)");
    }
  }
  if (session.empty() || mesh.empty())
    throw InputError(std::string("--session/--mesh"), "both are needed");
  const Session s = Session::open(session);
  const TriangleMesh visible = readMesh(s.groundTruthVisibleMesh());
  const TriangleMesh subject_file = readMesh(s.groundTruthSubjectMesh());

  const sim::SubjectChoice choice = sim::loadSubject(so);
  const sim::ScanSimulation run(so, choice.mesh, choice.head_height_m, choice.source);
  const TriangleMesh& subject = run.scene().subject();
  const std::size_t n = subject.faces.size();
  const FaceCounts c = countMeasurements(run);
  const auto seen = facesWhere(n, [&](std::size_t f) { return c.frames[f] > 0; });
  const std::size_t seen_faces = static_cast<std::size_t>(std::count(seen.begin(), seen.end(), 1));
  std::printf("subject faces %zu, measured at least once %zu, visible.ply %zu\n", n, seen_faces,
              visible.faces.size());
  if (seen_faces != visible.faces.size())
    throw InputError(session.string(),
                     "the options given do not remake this session's visible.ply");

  const fusion::FusionParams params = reconstructParams(s);
  const AxisBox region = fusion::volumeBox(params.volume);
  if (s.estimatedPoses().empty())
    throw InputError(session / "estimated" / "poses.txt", "no estimated poses (run reconstruct)");
  const Pose T_truth_rec = fusion::trajectoryAlignment(s.estimatedPoses(), s);
  const double support_z = fusion::groundTruthSupportZ(s);
  const TriangleMesh rec = readMesh(mesh);
  const compare::TriangleIndex subject_index(subject_file, "subject.ply");

  auto metric = [&](const std::string& name, const std::vector<std::uint8_t>& keep) {
    const TriangleMesh v = sim::keptFaces(subject, keep);
    const fusion::SurfaceAccuracy a =
        fusion::surfaceAccuracy(rec, subject_file, v, region, 0.02, T_truth_rec, support_z);
    const Eigen::Vector3d w = T_truth_rec * a.worst_point_m;
    std::printf(
        "%-14s %7zu faces  %.2f / %.2f / %5.2f  extra %5.2f  missing %5.2f"
        "  worst (%.3f %.3f %.3f), %.2f mm from subject.ply\n",
        name.c_str(), v.faces.size(), a.mean_m * 1e3, a.rms_m * 1e3, a.max_m * 1e3,
        a.max_reconstruction_to_truth_m * 1e3, a.max_truth_to_reconstruction_m * 1e3, w.x(), w.y(),
        w.z(), subject_index.closest(w).distance * 1e3);
  };
  std::printf(
      "rule           faces          mean / RMS / max mm  (extra: reconstruction to "
      "truth, missing: truth to reconstruction; worst point in the world)\n");
  metric("visible.ply", seen);
  for (int k : {2, 3, 5, 8})
    metric("frames>=" + std::to_string(k),
           facesWhere(n, [&](std::size_t f) { return c.frames[f] >= k; }));
  for (int k : {2, 3, 5, 10})
    metric("pixels>=" + std::to_string(k),
           facesWhere(n, [&](std::size_t f) { return c.pixels[f] >= k; }));
  for (int deg : {70, 72, 74})
    metric("incidence<" + std::to_string(deg), facesWhere(n, [&](std::size_t f) {
             return c.frames[f] > 0 && c.best_incidence_deg[f] < deg;
           }));

  // The missing side of visible.ply, face by face: which seen faces the
  // reconstruction is far from, and how often they were measured.
  TriangleMesh rec_world = rec;
  for (Vec3f& v : rec_world.vertices)
    v = (T_truth_rec * v.cast<double>()).cast<float>();
  const compare::TriangleIndex rec_index(rec_world, "reconstruction");
  std::map<int, std::pair<int, double>> by_frames;  // frames -> (faces, largest distance)
  std::printf("seen faces with a corner more than %.1f mm from the reconstruction:\n", worst_mm);
  for (std::size_t f = 0; f < n; ++f) {
    if (!seen[f]) continue;
    double d = 0;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d p = subject.vertices[subject.faces[f][k]].cast<double>();
      centre += p / 3;
      d = std::max(d, rec_index.closest(p).distance);
    }
    if (centre.z() < support_z + 0.005 || d * 1e3 <= worst_mm) continue;
    std::printf("  face %zu at (%.3f %.3f %.3f): %.1f mm; %d frames, %d pixels, best %.1f deg\n", f,
                centre.x(), centre.y(), centre.z(), d * 1e3, c.frames[f], c.pixels[f],
                c.best_incidence_deg[f]);
    auto& [faces, largest] = by_frames[std::min(c.frames[f], 10)];
    ++faces;
    largest = std::max(largest, d * 1e3);
  }
  for (const auto& [frames, v] : by_frames)
    std::printf("  measured in %s%d frames: %d faces, up to %.1f mm\n", frames == 10 ? ">= " : "",
                frames, v.first, v.second);
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "seen_count: %s\n", e.what());
  return 1;
}
