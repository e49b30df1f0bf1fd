#include "tests/engine/selection/test_scenes.h"

#include <cmath>
#include <map>
#include <tuple>

#include "engine/subject/procedural_bust.h"

namespace headscan::test {

TriangleMesh gridQuad(const Eigen::Vector3d& origin, const Eigen::Vector3d& a,
                      const Eigen::Vector3d& b, double spacing) {
  const int na = std::max(1, static_cast<int>(std::ceil(a.norm() / spacing)));
  const int nb = std::max(1, static_cast<int>(std::ceil(b.norm() / spacing)));
  TriangleMesh m;
  for (int j = 0; j <= nb; ++j)
    for (int i = 0; i <= na; ++i)
      m.vertices.push_back((origin + a * (double(i) / na) + b * (double(j) / nb)).cast<float>());
  for (int j = 0; j < nb; ++j)
    for (int i = 0; i < na; ++i) {
      const int v0 = j * (na + 1) + i, v1 = v0 + 1, v2 = v0 + na + 1, v3 = v2 + 1;
      m.faces.emplace_back(v0, v1, v3);
      m.faces.emplace_back(v0, v3, v2);
    }
  return m;
}

TriangleMesh gridBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double spacing) {
  const Eigen::Vector3d d = hi - lo;
  const Eigen::Vector3d X(d.x(), 0, 0), Y(0, d.y(), 0), Z(0, 0, d.z());
  TriangleMesh m;
  m.append(gridQuad(lo, Y, X, spacing));      // bottom, -z
  m.append(gridQuad(lo + Z, X, Y, spacing));  // top, +z
  m.append(gridQuad(lo, X, Z, spacing));      // -y
  m.append(gridQuad(lo + Y, Z, X, spacing));  // +y
  m.append(gridQuad(lo, Z, Y, spacing));      // -x
  m.append(gridQuad(lo + X, Y, Z, spacing));  // +x
  return m;
}

std::vector<Pose> cameraLoop(const Eigen::Vector3d& target, double radius, double height, int n) {
  std::vector<Pose> poses;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    const Eigen::Vector3d eye(target.x() + radius * std::cos(a), target.y() + radius * std::sin(a),
                              height);
    poses.push_back(lookAt(eye, target));
  }
  return poses;
}

namespace {

void add(LabelledScene& s, const std::string& name, const TriangleMesh& m) {
  const int label = static_cast<int>(s.names.size());
  s.names.push_back(name);
  s.mesh.append(m);
  s.face_label.insert(s.face_label.end(), m.faces.size(), label);
}

void addRoom(LabelledScene& s) {
  add(s, "floor", gridQuad({-3, -3, 0}, {6, 0, 0}, {0, 6, 0}, 0.05));
  add(s, "wall-west", gridQuad({-2.4, -3, 0}, {0, 6, 0}, {0, 0, 2.6}, 0.05));
  add(s, "wall-north", gridQuad({-3, 2.6, 0}, {0, 0, 2.6}, {6, 0, 0}, 0.05));
  TriangleMesh chair = gridBox({-1.75, 0.7, 0.42}, {-1.35, 1.1, 0.46}, 0.03);
  chair.append(gridBox({-1.75, 0.7, 0.46}, {-1.71, 1.1, 0.95}, 0.03));
  add(s, "chair", chair);
}

}  // namespace

LabelledScene makeTableScene(const TriangleMesh& bust) {
  LabelledScene s;
  TriangleMesh b = bust;
  b.transform(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 0.75 - bust.bounds().min.z()));
  const double top = b.bounds().max.z();
  add(s, "subject", b);
  TriangleMesh table = gridBox({-0.6, -0.4, 0.72}, {0.6, 0.4, 0.75}, 0.02);
  for (int i = 0; i < 4; ++i) {
    const double lx = (i & 1) ? 0.52 : -0.57, ly = (i & 2) ? 0.32 : -0.37;
    table.append(gridBox({lx, ly, 0}, {lx + 0.05, ly + 0.05, 0.72}, 0.03));
  }
  add(s, "table", table);
  addRoom(s);
  s.support_z = 0.75;
  s.crown_z = top;
  const Eigen::Vector3d target(0, 0, top - 0.115);
  s.poses = cameraLoop(target, 1.0, target.z() + 0.08, 36);
  return s;
}

LabelledScene makeSeatedScene(const TriangleMesh& bust) {
  LabelledScene s;
  TriangleMesh b = bust;
  const AxisBox bb = bust.bounds();
  const double base = 1.25 - bb.size().z();
  b.transform(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, base - bb.min.z()));
  add(s, "subject", b);
  const double hw = 0.5 * bb.size().x(), hd = 0.5 * bb.size().y();
  TriangleMesh person =
      gridBox({-0.85 * hw, -0.85 * hd, 0.46}, {0.85 * hw, 0.85 * hd, base + 0.01}, 0.02);
  person.append(gridBox({-0.17, 0.0, 0.46}, {-0.02, 0.45, 0.60}, 0.02));
  person.append(gridBox({0.02, 0.0, 0.46}, {0.17, 0.45, 0.60}, 0.02));
  add(s, "person", person);
  TriangleMesh chair = gridBox({-0.22, -0.27, 0.42}, {0.22, 0.17, 0.46}, 0.02);
  chair.append(gridBox({-0.22, -0.31, 0.46}, {0.22, -0.27, std::min(base - 0.02, 0.81)}, 0.02));
  add(s, "chair", chair);
  addRoom(s);
  s.support_z = base;
  s.crown_z = 1.25;
  const Eigen::Vector3d target(0, 0, 1.25 - 0.115);
  s.poses = cameraLoop(target, 1.0, target.z() + 0.08, 36);
  return s;
}

const BustParams& testBustParams() {
  static const BustParams p = [] {
    BustParams b;
    b.voxel_m = 0.003;
    return b;
  }();
  return p;
}

const TriangleMesh& testBust() {
  static const TriangleMesh bust = makeProceduralBust(testBustParams());
  return bust;
}

double labelArea(const LabelledScene& s, int label, double min_z, const std::vector<char>& keep) {
  double a = 0;
  for (std::size_t f = 0; f < s.mesh.faces.size(); ++f) {
    const int l = s.face_label[f];
    if (label >= 0 ? l != label : l == 0) continue;
    if (!keep.empty() && !keep[f]) continue;
    const auto& t = s.mesh.faces[f];
    const Vec3f p0 = s.mesh.vertices[t[0]], p1 = s.mesh.vertices[t[1]], p2 = s.mesh.vertices[t[2]];
    if ((p0.z() + p1.z() + p2.z()) / 3 < min_z) continue;
    a += 0.5 * (p1 - p0).cross(p2 - p0).norm();
  }
  return a;
}

std::vector<char> keptFaces(const LabelledScene& s, const TriangleMesh& cropped) {
  auto key = [](const Vec3f& c) {
    return std::make_tuple(std::lround(c.x() * 1e5), std::lround(c.y() * 1e5),
                           std::lround(c.z() * 1e5));
  };
  std::map<std::tuple<long, long, long>, int> kept;
  for (const auto& t : cropped.faces)
    ++kept[key((cropped.vertices[t[0]] + cropped.vertices[t[1]] + cropped.vertices[t[2]]) / 3)];
  std::vector<char> out(s.mesh.faces.size(), 0);
  for (std::size_t f = 0; f < s.mesh.faces.size(); ++f) {
    const auto& t = s.mesh.faces[f];
    auto it =
        kept.find(key((s.mesh.vertices[t[0]] + s.mesh.vertices[t[1]] + s.mesh.vertices[t[2]]) / 3));
    if (it != kept.end() && it->second > 0) {
      out[f] = 1;
      --it->second;
    }
  }
  return out;
}

}  // namespace headscan::test
