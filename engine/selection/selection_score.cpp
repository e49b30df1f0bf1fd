// Scoring a selection against the simulator's ground truth (see
// selection_score.h).

#include "engine/selection/selection_score.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "engine/compare/alignment.h"
#include "engine/compare/distance.h"
#include "engine/compare/sampling.h"
#include "engine/core/error.h"

namespace headscan {

namespace {

std::vector<Vec3d> areaSamples(const TriangleMesh& mesh, std::size_t count,
                               const Progress& progress) {
  compare::SamplingParams sp;
  sp.method = compare::Sampling::Face;
  sp.samples = count;
  sp.seed = 7;
  return compare::sampleSurface(mesh, sp, progress).points;
}

// Fraction of `points` with a point of the indexed surface within `tol`.
double coveredFraction(const std::vector<Vec3d>& points, const compare::TriangleIndex& index,
                       double tol, const Progress& progress) {
  std::size_t near = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if ((i & 4095) == 0) progress.checkCancelled();
    if (index.closest(points[i], tol).face >= 0) ++near;
  }
  return points.empty() ? 0.0 : static_cast<double>(near) / static_cast<double>(points.size());
}

}  // namespace

SelectionScore scoreSelection(const TriangleMesh& selected, const TriangleMesh& subject,
                              const TriangleMesh& visible, const Eigen::Vector3d& up,
                              double cut_height_m, const SelectionScoreParams& params,
                              const TriangleMesh* reconstruction, const Progress& progress,
                              const TriangleMesh* person) {
  if (!up.allFinite() || up.norm() < 1e-9) throw InputError(std::string("up"), "not a direction");
  if (!(params.tolerance_m > 0) || !std::isfinite(params.tolerance_m))
    throw InputError(std::string("tolerance"), "must be a positive length in metres");
  if (params.samples == 0) throw InputError(std::string("samples"), "must be at least 1");
  if (!(params.align_trim_fraction > 0 && params.align_trim_fraction <= 1))
    throw InputError(std::string("align_trim_fraction"), "must be in (0, 1]");
  compare::validateMesh(selected, "selected");
  compare::validateMesh(subject, "subject");
  compare::validateMesh(visible, "visible");
  if (reconstruction) compare::validateMesh(*reconstruction, "reconstruction");
  if (person) compare::validateMesh(*person, "person");
  const Eigen::Vector3d u = up.normalized();

  SelectionScore s;
  progress.report(0.0, "score: samples");
  std::vector<Vec3d> vis;
  for (const Vec3d& p : areaSamples(visible, params.samples, progress))
    if (u.dot(p) >= cut_height_m) vis.push_back(p);
  if (vis.empty())
    throw InputError(std::string("visible"),
                     "no visible area above the cut height " + std::to_string(cut_height_m) + " m");
  s.visible_samples = vis.size();

  TriangleMesh sel = selected;
  TriangleMesh rec;
  if (reconstruction) rec = *reconstruction;
  if (params.align) {
    progress.report(0.1, "score: align");
    compare::AlignParams ap;
    ap.coarse = compare::CoarseAlignment::None;  // already close: only the drift to undo
    ap.trim_fraction = params.align_trim_fraction;
    compare::AlignResult ar;
    if (!person) {
      ar = compare::alignMeshes(sel, subject, ap, progress.sub(0.1, 0.5));
    } else {
      // First onto the whole person, so the kept chest does not pull; then
      // the part of the selection above the subject's base (2 cm over it,
      // more than the frame offset) alone onto the subject, so the
      // reconstruction's torso, whose box edges the TSDF rounds, does not
      // tilt the head either.
      TriangleMesh person_all = subject;
      person_all.append(*person);
      ar = compare::alignMeshes(sel, person_all, ap, progress.sub(0.1, 0.3));
      TriangleMesh head = sel;
      compare::applySimilarity(head, ar.transform);
      double base = std::numeric_limits<double>::infinity();
      for (const Vec3f& v : subject.vertices)
        base = std::min(base, u.dot(v.cast<double>()));
      base += 0.02;
      std::vector<Vec3i> faces;
      for (const Vec3i& f : head.faces)
        if (u.dot(head.vertices[f[0]].cast<double>()) >= base &&
            u.dot(head.vertices[f[1]].cast<double>()) >= base &&
            u.dot(head.vertices[f[2]].cast<double>()) >= base)
          faces.push_back(f);
      if (faces.size() >= 100) {
        head.faces = std::move(faces);
        const compare::AlignResult fine =
            compare::alignMeshes(head, subject, ap, progress.sub(0.3, 0.5));
        ar.transform = fine.transform * ar.transform;
        ar.rms_point_to_point = fine.rms_point_to_point;
      }
    }
    compare::applySimilarity(sel, ar.transform);
    if (reconstruction) compare::applySimilarity(rec, ar.transform);
    // The shift where the subject is (a rotation about the origin moves it too).
    const Eigen::Vector3d c = subject.bounds().center();
    s.align_shift_m = (ar.transform.apply(c) - c).norm();
    s.align_angle_deg = ar.transform.angle() * 180.0 / M_PI;
    s.align_rms_m = ar.rms_point_to_point;
  }

  progress.report(0.5, "score: kept");
  const compare::TriangleIndex selIndex(sel, "selected");
  s.visible_kept = coveredFraction(vis, selIndex, params.tolerance_m, progress);
  if (params.keep_failed_samples)
    for (const Vec3d& p : vis)
      if (selIndex.closest(p, params.tolerance_m).face < 0) s.missed_samples.push_back(p);
  s.visible_reconstructed = 1.0;
  if (reconstruction) {
    const compare::TriangleIndex recIndex(rec, "reconstruction");
    s.visible_reconstructed = coveredFraction(vis, recIndex, params.tolerance_m, progress);
    if (params.keep_failed_samples)
      for (const Vec3d& p : vis)
        if (recIndex.closest(p, params.tolerance_m).face < 0)
          s.unreconstructed_samples.push_back(p);
  }
  progress.report(0.8, "score: other");
  const std::vector<Vec3d> own = areaSamples(sel, params.samples, progress);
  s.selected_samples = own.size();
  const compare::TriangleIndex subjectIndex(subject, "subject");
  std::optional<compare::TriangleIndex> personIndex;
  if (person) personIndex.emplace(*person, "person");
  std::size_t onSubject = 0, onPerson = 0;
  for (std::size_t i = 0; i < own.size(); ++i) {
    if ((i & 4095) == 0) progress.checkCancelled();
    if (subjectIndex.closest(own[i], params.tolerance_m).face >= 0)
      ++onSubject;
    else if (personIndex && personIndex->closest(own[i], params.tolerance_m).face >= 0)
      ++onPerson;
    else if (params.keep_failed_samples)
      s.other_samples.push_back(own[i]);
  }
  const double n = own.empty() ? 1.0 : static_cast<double>(own.size());
  s.person_fraction = static_cast<double>(onPerson) / n;
  s.other_fraction = 1.0 - static_cast<double>(onSubject + onPerson) / n;
  progress.report(1.0, "score");
  return s;
}

}  // namespace headscan
