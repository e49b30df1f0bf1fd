#include "devices/sim/hair.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/core/error.h"

namespace headscan::sim {

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;

void require(bool ok, const char* field, const std::string& why) {
  if (!ok) throw InputError(std::string("hair.") + field, why);
}

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3 - 2 * x);
}
}  // namespace

void HairParams::validate() const {
  require(std::isfinite(thickness_m) && thickness_m >= 0 && thickness_m <= 0.05, "thickness_m",
          "must be in [0, 0.05] m");
  require(std::isfinite(hairline_front_deg) && std::abs(hairline_front_deg) < 90,
          "hairline_front_deg", "must be in (-90, 90) degrees");
  require(std::isfinite(hairline_back_deg) && std::abs(hairline_back_deg) < 90, "hairline_back_deg",
          "must be in (-90, 90) degrees");
  require(std::isfinite(blend_deg) && blend_deg > 0 && blend_deg <= 60, "blend_deg",
          "must be in (0, 60] degrees");
  require(std::isfinite(reflectivity) && reflectivity > 0 && reflectivity <= 1, "reflectivity",
          "must be in (0, 1] (relative to skin)");
  require(std::isfinite(min_relative_amplitude) && min_relative_amplitude >= 0 &&
              min_relative_amplitude < 1,
          "min_relative_amplitude", "must be in [0, 1)");
}

nlohmann::json HairParams::toJson() const {
  return {{"enabled", enabled},
          {"model",
           "smooth spherical cap over the back and top of the head; near-infrared amplitude k "
           "cos(theta): no return below min_relative_amplitude, returns rising linearly to "
           "twice it; axial sigma of the Kinect v2 model / sqrt(k) (shot noise, Lange & Seitz "
           "2001)"},
          {"thickness_m", thickness_m},
          {"hairline_front_deg", hairline_front_deg},
          {"hairline_back_deg", hairline_back_deg},
          {"blend_deg", blend_deg},
          {"reflectivity", reflectivity},
          {"min_relative_amplitude", min_relative_amplitude}};
}

HairCap applyHair(Scene& scene, const HairParams& p, double head_height_m) {
  p.validate();
  if (!(head_height_m > 0) || !std::isfinite(head_height_m))
    throw InputError(std::string("hair"), "needs a positive head height");
  if (scene.parts.empty()) throw InputError(std::string("hair"), "the scene has no subject");
  TriangleMesh& m = scene.parts.front().mesh;
  const AxisBox b = m.bounds();
  HairCap cap;
  // The cranium's centre: 0.43 of the chin-to-crown height below the crown
  // (the procedural bust's skull centre), midway front to back over the
  // part of the head above it.
  const double cz = b.max.z() - 0.43 * head_height_m;
  double ylo = 1e9, yhi = -1e9;
  for (const auto& v : m.vertices)
    if (v.z() > cz) {
      ylo = std::min(ylo, static_cast<double>(v.y()));
      yhi = std::max(yhi, static_cast<double>(v.y()));
    }
  if (ylo > yhi) throw InputError(std::string("hair"), "the subject has no head above its centre");
  cap.centre_m = Eigen::Vector3d(0, 0.5 * (ylo + yhi), cz);

  // Weight of the cap at each vertex from its direction: 0 below the
  // hairline's blend, 1 above it.
  std::vector<double> w(m.vertices.size(), 0.0);
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    const Eigen::Vector3d d = m.vertices[i].cast<double>() - cap.centre_m;
    const double horiz = std::hypot(d.x(), d.y());
    if (horiz < 1e-12 && std::abs(d.z()) < 1e-12) continue;
    const double elevation = std::atan2(d.z(), horiz) / kDeg;
    // Azimuth from the face direction (+y): cos = 1 at the forehead, -1 at the nape.
    const double cos_az = horiz > 1e-12 ? d.y() / horiz : 1.0;
    const double line =
        p.hairline_back_deg + (p.hairline_front_deg - p.hairline_back_deg) * 0.5 * (1 + cos_az);
    w[i] = smoothstep((elevation - line) / p.blend_deg + 0.5);
  }
  // The cap covers the skull wherever the hair is (its radius the skull's
  // farthest point under the hair plus the hair's thickness), so no bump of
  // the skull shows through.
  double r_max = 0;
  for (std::size_t i = 0; i < m.vertices.size(); ++i)
    if (w[i] >= 0.5) r_max = std::max(r_max, (m.vertices[i].cast<double>() - cap.centre_m).norm());
  if (r_max <= 0)
    throw InputError(std::string("hair"), "no part of the subject is above the hairline");
  cap.radius_m = r_max + p.thickness_m;

  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    if (w[i] <= 0) continue;
    const Eigen::Vector3d d = m.vertices[i].cast<double>() - cap.centre_m;
    const double r = d.norm();
    if (r <= 0) continue;
    const double r_new = r + w[i] * (cap.radius_m - r);
    if (r_new <= r) continue;  // hair lies on the skin, never inside it
    m.vertices[i] = (cap.centre_m + d * (r_new / r)).cast<float>();
    ++cap.moved_vertices;
  }
  if (m.hasNormals()) m.computeVertexNormals();

  std::vector<float>& refl = scene.parts.front().reflectivity;
  refl.assign(m.faces.size(), 1.0f);
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    const auto& face = m.faces[f];
    const double mean_w =
        (w[static_cast<std::size_t>(face[0])] + w[static_cast<std::size_t>(face[1])] +
         w[static_cast<std::size_t>(face[2])]) /
        3.0;
    if (mean_w >= 0.5) {
      refl[f] = static_cast<float>(p.reflectivity);
      ++cap.hair_faces;
    }
  }
  return cap;
}

}  // namespace headscan::sim
