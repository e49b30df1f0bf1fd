// Choosing the subject is kept apart from the rest of the simulator so that
// code which brings its own mesh (tests, tools) does not link the procedural
// bust and the mesh readers.

#include <algorithm>

#include "devices/sim/simulator.h"
#include "engine/core/error.h"
#include "engine/io/mesh_io.h"
#include "engine/subject/procedural_bust.h"

namespace headscan::sim {

SubjectChoice loadSubject(const SimulationOptions& options, const Progress& progress) {
  SubjectChoice c;
  if (options.subject_file) {
    const auto& file = *options.subject_file;
    TriangleMesh m = readMesh(file);
    // A file's scale is unknown (most of shared/data/heads is normalised):
    // the whole model is scaled to the given height, 0.30 m (a head and
    // neck) by default.
    const double height = options.subject_height_m.value_or(0.30);
    c.mesh = uprightSubject(std::move(m), height, file.string(), options.subject_z_up);
    c.head_height_m = std::min(0.23, height);
    c.source = file.string();
  } else {
    BustParams p;
    p.head_height_m = options.subject_height_m.value_or(0.23);
    p.shoulders = options.bust_shoulders;
    c.mesh = makeProceduralBust(p, progress);
    c.head_height_m = p.head_height_m;
    c.source = "procedural bust (head height " + std::to_string(p.head_height_m) + " m" +
               (p.shoulders ? ")" : ", head and neck only)");
  }
  return c;
}

SimulationSummary simulateSession(const SimulationOptions& options,
                                  const std::filesystem::path& dir, const Progress& progress) {
  options.validate();
  SubjectChoice subject = loadSubject(options, progress.sub(0.0, 0.1));
  ScanSimulation sim(options, std::move(subject.mesh), subject.head_height_m, subject.source);
  return writeSimulatedSession(sim, dir, progress.sub(0.1, 1.0));
}

}  // namespace headscan::sim
