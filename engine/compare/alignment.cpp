#include "engine/compare/alignment.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numeric>

#include "engine/compare/distance.h"
#include "engine/compare/sampling.h"
#include "engine/core/error.h"

namespace headscan::compare {

namespace {
// A literal source name would be ambiguous between InputError's string and path constructors.
InputError inputError(const std::string& source, const std::string& reason) {
  return InputError(source, reason);
}
}  // namespace

Eigen::Matrix4d Similarity::matrix() const {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = scale * rotation;
  m.topRightCorner<3, 1>() = translation;
  return m;
}

Similarity Similarity::operator*(const Similarity& first) const {
  Similarity out;
  out.scale = scale * first.scale;
  out.rotation = rotation * first.rotation;
  out.translation = scale * (rotation * first.translation) + translation;
  return out;
}

Similarity Similarity::inverse() const {
  Similarity out;
  out.scale = 1.0 / scale;
  out.rotation = rotation.transpose();
  out.translation = -(out.scale * (out.rotation * translation));
  return out;
}

double Similarity::angle() const {
  return Eigen::AngleAxisd(rotation).angle();
}

void applySimilarity(TriangleMesh& mesh, const Similarity& t) {
  for (Vec3f& v : mesh.vertices)
    v = t.apply(v.cast<double>()).cast<float>();
  for (Vec3f& n : mesh.normals)
    n = (t.rotation * n.cast<double>()).cast<float>();
}

Similarity umeyama(const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to,
                   bool with_scale) {
  if (from.size() != to.size())
    throw inputError("point pairs", "as many points on A as on B are needed (" +
                                        std::to_string(from.size()) + " against " +
                                        std::to_string(to.size()) + ")");
  if (from.size() < 3)
    throw inputError("point pairs",
                     "at least 3 pairs are needed (got " + std::to_string(from.size()) + ")");
  for (std::size_t i = 0; i < from.size(); ++i) {
    if (!from[i].allFinite() || !to[i].allFinite())
      throw inputError("point pairs", "pair " + std::to_string(i) + " has a non-finite coordinate");
  }
  const double n = static_cast<double>(from.size());
  Eigen::Vector3d mu_x = Eigen::Vector3d::Zero(), mu_y = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < from.size(); ++i) {
    mu_x += from[i];
    mu_y += to[i];
  }
  mu_x /= n;
  mu_y /= n;
  Eigen::Matrix3d sigma = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d cov_x = Eigen::Matrix3d::Zero();
  double var_x = 0.0;
  for (std::size_t i = 0; i < from.size(); ++i) {
    const Eigen::Vector3d dx = from[i] - mu_x;
    sigma += (to[i] - mu_y) * dx.transpose();
    cov_x += dx * dx.transpose();
    var_x += dx.squaredNorm();
  }
  sigma /= n;
  var_x /= n;
  const Eigen::JacobiSVD<Eigen::Matrix3d> spread(cov_x);
  if (!(spread.singularValues()(1) > 1e-12 * std::max(1e-300, spread.singularValues()(0))))
    throw inputError("point pairs",
                     "the points on A are collinear or coincident; the rotation is undetermined");
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(sigma, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d s = Eigen::Matrix3d::Identity();
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0.0) s(2, 2) = -1.0;
  Similarity out;
  out.rotation = svd.matrixU() * s * svd.matrixV().transpose();
  out.scale = with_scale ? (svd.singularValues().asDiagonal() * s).trace() / var_x : 1.0;
  if (!(out.scale > 0.0) || !std::isfinite(out.scale))
    throw inputError("point pairs", "the pairs give no positive scale");
  out.translation = mu_y - out.scale * (out.rotation * mu_x);
  return out;
}

namespace {

struct Moments {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
};

Moments momentsOf(const std::vector<Vec3d>& points) {
  Moments m;
  for (const Vec3d& p : points)
    m.mean += p;
  m.mean /= static_cast<double>(points.size());
  for (const Vec3d& p : points)
    m.covariance += (p - m.mean) * (p - m.mean).transpose();
  m.covariance /= static_cast<double>(points.size());
  return m;
}

struct IcpOutcome {
  Similarity transform;
  int iterations = 0;
  bool converged = false;
  double rms_plane = 0.0;
  double rms_point = 0.0;
  double kept_fraction = 0.0;
};

struct Pair {
  double distance;
  std::size_t index;
};

// Correspondences of the transformed samples, then the kept (trimmed) set
// sorted closest first. Fills y (transformed samples) and hits.
std::size_t correspond(const std::vector<Vec3d>& samples, const Similarity& t,
                       const TriangleIndex& target, double trim, std::vector<Vec3d>& y,
                       std::vector<TriangleIndex::Hit>& hits, std::vector<Pair>& kept,
                       const Progress& progress) {
  y.resize(samples.size());
  hits.resize(samples.size());
  std::atomic<bool> stop{false};
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, samples.size(), 1024),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      if (stop.load(std::memory_order_relaxed)) return;
                      if (progress.cancelled()) {
                        stop = true;
                        return;
                      }
                      for (std::size_t i = r.begin(); i != r.end(); ++i) {
                        y[i] = t.apply(samples[i]);
                        hits[i] = target.closest(y[i]);
                      }
                    });
  if (stop) throw Cancelled();
  kept.clear();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (hits[i].face >= 0) kept.push_back({hits[i].distance, i});
  }
  const auto keep = static_cast<std::size_t>(std::ceil(trim * static_cast<double>(kept.size())));
  const std::size_t k =
      std::clamp<std::size_t>(keep, std::min<std::size_t>(kept.size(), 3), kept.size());
  std::nth_element(kept.begin(), kept.begin() + static_cast<std::ptrdiff_t>(k == 0 ? 0 : k - 1),
                   kept.end(),
                   [](const Pair& a, const Pair& b) { return a.distance < b.distance; });
  kept.resize(k);
  return k;
}

IcpOutcome runIcp(const std::vector<Vec3d>& samples, const TriangleIndex& target, Similarity start,
                  const AlignParams& params, int iterations, double diagonal,
                  const Progress& progress) {
  IcpOutcome out;
  out.transform = start;
  std::vector<Vec3d> y;
  std::vector<TriangleIndex::Hit> hits;
  std::vector<Pair> kept;
  const int unknowns = params.scale ? 7 : 6;
  for (int it = 0; it < iterations; ++it) {
    progress.checkCancelled();
    progress.report(static_cast<double>(it) / iterations, "ICP");
    const std::size_t k =
        correspond(samples, out.transform, target, params.trim_fraction, y, hits, kept, progress);
    if (k < static_cast<std::size_t>(unknowns)) break;
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const Pair& p : kept)
      c += y[p.index];
    c /= static_cast<double>(k);
    double spread = 0.0;
    for (const Pair& p : kept)
      spread += (y[p.index] - c).squaredNorm();
    const double L = std::sqrt(spread / static_cast<double>(k));
    if (!(L > 0.0)) break;
    // Linearised step about the centroid c of the kept points, lengths in
    // units of L so rotation, translation and scale are equally conditioned:
    // y' = c + (1 + s)(I + [w]x)(y - c) + tau, unknowns (L w, tau, L s).
    Eigen::Matrix<double, 7, 7> jtj = Eigen::Matrix<double, 7, 7>::Zero();
    Eigen::Matrix<double, 7, 1> jtr = Eigen::Matrix<double, 7, 1>::Zero();
    for (const Pair& p : kept) {
      const Vec3d& n = hits[p.index].normal;
      const Vec3d d = (y[p.index] - c) / L;
      Eigen::Matrix<double, 7, 1> row;
      row << d.cross(n), n, d.dot(n);
      const double r = (y[p.index] - hits[p.index].point).dot(n);
      jtj += row * row.transpose();
      jtr += row * r;
    }
    Eigen::Matrix<double, 7, 1> u = Eigen::Matrix<double, 7, 1>::Zero();
    if (params.scale) {
      u = jtj.ldlt().solve(-jtr);
    } else {
      u.head<6>() = jtj.topLeftCorner<6, 6>().ldlt().solve(-jtr.head<6>());
    }
    if (!u.allFinite()) break;
    const Eigen::Vector3d w = u.head<3>() / L;
    const Eigen::Vector3d tau = u.segment<3>(3);
    const double s = params.scale ? u(6) / L : 0.0;
    Similarity step;
    step.rotation = w.norm() > 0.0 ? Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix()
                                   : Eigen::Matrix3d::Identity();
    step.scale = std::max(1e-3, 1.0 + s);  // a wild first step must not flip or collapse the mesh
    step.translation = c + tau - step.scale * (step.rotation * c);
    out.transform = step * out.transform;
    out.iterations = it + 1;
    const double moved = tau.norm() + std::abs(s) * L;
    if (w.norm() < params.convergence_rotation_rad &&
        moved < params.convergence_relative * diagonal) {
      out.converged = true;
      break;
    }
  }
  // Residuals of the final transform.
  const std::size_t k =
      correspond(samples, out.transform, target, params.trim_fraction, y, hits, kept, progress);
  double plane = 0.0, point = 0.0;
  for (const Pair& p : kept) {
    plane += std::pow((y[p.index] - hits[p.index].point).dot(hits[p.index].normal), 2);
    point += p.distance * p.distance;
  }
  if (k > 0) {
    out.rms_plane = std::sqrt(plane / static_cast<double>(k));
    out.rms_point = std::sqrt(point / static_cast<double>(k));
  }
  out.kept_fraction =
      samples.empty() ? 0.0 : static_cast<double>(k) / static_cast<double>(samples.size());
  return out;
}

void validateParams(const AlignParams& p) {
  if (!(p.trim_fraction > 0.0 && p.trim_fraction <= 1.0))
    throw inputError("trim_fraction",
                     "must be in (0, 1] (got " + std::to_string(p.trim_fraction) + ")");
  if (p.samples < 10)
    throw inputError("samples",
                     "ICP needs at least 10 samples (got " + std::to_string(p.samples) + ")");
  if (p.max_iterations < 1) throw inputError("max_iterations", "must be at least 1");
  if (p.candidate_iterations < 0) throw inputError("candidate_iterations", "must not be negative");
}

}  // namespace

AlignResult alignMeshes(const TriangleMesh& a, const TriangleMesh& b, const AlignParams& params,
                        const Progress& progress) {
  validateParams(params);
  validateMesh(a, "A");
  const TriangleIndex index_b(b, "B");
  const double diagonal = b.bounds().diagonal();

  SamplingParams sp;
  sp.method = Sampling::Face;
  sp.samples = params.samples;
  sp.seed = params.seed;
  const std::vector<Vec3d> samples = sampleSurface(a, sp, progress.sub(0.0, 0.05)).points;

  AlignResult result;
  std::vector<Similarity> candidates;
  if (params.coarse == CoarseAlignment::PointPairs) {
    std::vector<Eigen::Vector3d> from, to;
    for (const auto& [pa, pb] : params.point_pairs) {
      from.push_back(pa);
      to.push_back(pb);
    }
    candidates.push_back(umeyama(from, to, params.scale));
    result.coarse = "point-pairs";
  } else if (params.coarse == CoarseAlignment::PrincipalAxes) {
    result.coarse = "principal-axes";
    SamplingParams sb = sp;
    const Moments ma = momentsOf(samples);
    const Moments mb = momentsOf(sampleSurface(b, sb, progress.sub(0.05, 0.1)).points);
    const double scale =
        params.scale ? std::sqrt(mb.covariance.trace() / ma.covariance.trace()) : 1.0;
    if (!(scale > 0.0) || !std::isfinite(scale))
      throw inputError("A", "has no spread to estimate a scale from");
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> ea(ma.covariance), eb(mb.covariance);
    auto centred = [&](const Eigen::Matrix3d& r) {
      Similarity t;
      t.scale = scale;
      t.rotation = r;
      t.translation = mb.mean - scale * (r * ma.mean);
      return t;
    };
    // The unrotated start first: scans of one subject are often already
    // roughly upright, and near-equal principal moments make the axes unstable.
    candidates.push_back(centred(Eigen::Matrix3d::Identity()));
    for (int flips = 0; flips < 4; ++flips) {
      Eigen::Vector3d signs(flips & 1 ? -1.0 : 1.0, flips & 2 ? -1.0 : 1.0, 1.0);
      Eigen::Matrix3d r = eb.eigenvectors() * signs.asDiagonal() * ea.eigenvectors().transpose();
      if (r.determinant() < 0.0) {
        signs(2) = -1.0;
        r = eb.eigenvectors() * signs.asDiagonal() * ea.eigenvectors().transpose();
      }
      candidates.push_back(centred(r));
    }
  } else {
    result.coarse = "none";
    candidates.push_back(Similarity{});
  }

  // Judge each candidate by a short ICP on a subset, keep the best start.
  Similarity start = candidates.front();
  if (candidates.size() > 1 && params.icp) {
    std::vector<Vec3d> subset;
    const std::size_t stride = std::max<std::size_t>(1, samples.size() / 2000);
    for (std::size_t i = 0; i < samples.size(); i += stride)
      subset.push_back(samples[i]);
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      const Progress step =
          progress.sub(0.1 + 0.3 * c / candidates.size(), 0.1 + 0.3 * (c + 1) / candidates.size());
      const IcpOutcome trial = runIcp(subset, index_b, candidates[c], params,
                                      params.candidate_iterations, diagonal, step);
      // Relative to the scale reached, so a shrunken candidate does not win by being small.
      const double score = trial.rms_point / trial.transform.scale;
      if (score < best) {
        best = score;
        start = trial.transform;
        result.coarse_transform = candidates[c];
      }
    }
  } else {
    result.coarse_transform = start;
  }

  if (!params.icp) {
    result.transform = start;
    const IcpOutcome measure =
        runIcp(samples, index_b, start, params, 0, diagonal, progress.sub(0.4, 1.0));
    result.rms_point_to_plane = measure.rms_plane;
    result.rms_point_to_point = measure.rms_point;
    result.kept_fraction = measure.kept_fraction;
    return result;
  }
  const IcpOutcome fine = runIcp(samples, index_b, start, params, params.max_iterations, diagonal,
                                 progress.sub(0.4, 1.0));
  result.transform = fine.transform;
  result.iterations = fine.iterations;
  result.converged = fine.converged;
  result.rms_point_to_plane = fine.rms_plane;
  result.rms_point_to_point = fine.rms_point;
  result.kept_fraction = fine.kept_fraction;
  progress.report(1.0, "ICP");
  return result;
}

}  // namespace headscan::compare
