#include "devices/sim/scene.h"

#include <cmath>

#include "engine/core/error.h"

namespace headscan::sim {

using Eigen::Vector3d;

std::string toString(SceneKind kind) {
  return kind == SceneKind::Table ? "table" : "seated";
}

SceneKind sceneKindFromString(const std::string& name) {
  if (name == "table") return SceneKind::Table;
  if (name == "seated") return SceneKind::Seated;
  throw InputError(std::string("--scene"),
                   "unknown scene '" + name + "' (expected table or seated)");
}

std::size_t Scene::triangleCount() const {
  std::size_t n = 0;
  for (const auto& p : parts)
    n += p.mesh.faces.size();
  return n;
}

nlohmann::json Scene::describe() const {
  nlohmann::json parts_json = nlohmann::json::array();
  for (const auto& p : parts) {
    const AxisBox b = p.mesh.bounds();
    parts_json.push_back({{"name", p.name},
                          {"triangles", p.mesh.faces.size()},
                          {"bounds_min_m", {b.min.x(), b.min.y(), b.min.z()}},
                          {"bounds_max_m", {b.max.x(), b.max.y(), b.max.z()}}});
  }
  return {{"kind", toString(kind)},
          {"frame", "world: z up, metres, subject neck axis on x = y = 0, face towards +y"},
          {"look_target_m", {look_target.x(), look_target.y(), look_target.z()}},
          {"sensor_height_m", sensor_height_m},
          {"support_z_m", support_z_m},
          {"triangles", triangleCount()},
          {"parts", parts_json}};
}

TriangleMesh makeQuad(const Vector3d& origin, const Vector3d& a, const Vector3d& b) {
  TriangleMesh m;
  m.vertices = {origin.cast<float>(), (origin + a).cast<float>(), (origin + a + b).cast<float>(),
                (origin + b).cast<float>()};
  m.faces = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

TriangleMesh makeBox(const Vector3d& lo, const Vector3d& hi) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back(static_cast<float>((i & 1) ? hi.x() : lo.x()),
                            static_cast<float>((i & 2) ? hi.y() : lo.y()),
                            static_cast<float>((i & 4) ? hi.z() : lo.z()));
  // Faces wound counter-clockwise seen from outside.
  m.faces = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
             {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

TriangleMesh makeSphere(const Vector3d& c, double r, int rings) {
  TriangleMesh m;
  const int segs = 2 * rings;
  constexpr double kPi = 3.14159265358979323846;
  for (int i = 0; i <= rings; ++i) {
    const double th = kPi * i / rings;
    for (int j = 0; j < segs; ++j) {
      const double ph = 2 * kPi * j / segs;
      m.vertices.emplace_back(
          (c + r * Vector3d(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)))
              .cast<float>());
    }
  }
  auto id = [segs](int i, int j) { return i * segs + (j % segs); };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segs; ++j) {
      if (i > 0) m.faces.emplace_back(id(i, j), id(i + 1, j), id(i, j + 1));
      if (i + 1 < rings) m.faces.emplace_back(id(i, j + 1), id(i + 1, j), id(i + 1, j + 1));
    }
  return m;
}

namespace {

void checkSubject(const TriangleMesh& m, const std::string& source) {
  if (m.faces.empty() || m.vertices.empty()) throw InputError(source, "the subject mesh is empty");
  for (const auto& v : m.vertices)
    if (!v.allFinite()) throw InputError(source, "the subject mesh has non-finite vertices");
  for (const auto& f : m.faces)
    for (int k = 0; k < 3; ++k)
      if (f[k] < 0 || static_cast<std::size_t>(f[k]) >= m.vertices.size())
        throw InputError(source, "the subject mesh has a face index out of range");
}

void addPart(Scene& s, const std::string& name, TriangleMesh m) {
  s.parts.push_back({name, std::move(m)});
}

// A simple four-legged chair with its seat centred at (cx, cy), backrest on
// the side of `back_dir` (a unit vector in the floor plane).
void addChair(Scene& s, const std::string& name, double cx, double cy, double seat_z,
              double back_dir_x, double back_dir_y, double back_top_z) {
  const double w = 0.22;  // half width of the seat
  TriangleMesh chair = makeBox({cx - w, cy - w, seat_z - 0.04}, {cx + w, cy + w, seat_z});
  for (int i = 0; i < 4; ++i) {
    const double lx = cx + ((i & 1) ? w - 0.03 : -w);
    const double ly = cy + ((i & 2) ? w - 0.03 : -w);
    chair.append(makeBox({lx, ly, 0.0}, {lx + 0.03, ly + 0.03, seat_z - 0.04}));
  }
  const double bx = cx + back_dir_x * (w - 0.02);
  const double by = cy + back_dir_y * (w - 0.02);
  const double hx = std::abs(back_dir_x) > 0.5 ? 0.02 : w;
  const double hy = std::abs(back_dir_y) > 0.5 ? 0.02 : w;
  chair.append(makeBox({bx - hx, by - hy, seat_z}, {bx + hx, by + hy, back_top_z}));
  addPart(s, name, std::move(chair));
}

void addRoom(Scene& s) {
  // A closed room 4.8 x 5.2 x 2.6 m, so every view has a background inside
  // the 4.5 m range, as in a real lab.
  addPart(s, "floor", makeQuad({-3, -3, 0}, {6, 0, 0}, {0, 6, 0}));
  addPart(s, "ceiling", makeQuad({-3, -3, 2.6}, {0, 6, 0}, {6, 0, 0}));
  addPart(s, "wall-west", makeQuad({-2.4, -3, 0}, {0, 6, 0}, {0, 0, 2.6}));
  addPart(s, "wall-east", makeQuad({2.4, -3, 0}, {0, 0, 2.6}, {0, 6, 0}));
  addPart(s, "wall-north", makeQuad({-3, 2.6, 0}, {0, 0, 2.6}, {6, 0, 0}));
  addPart(s, "wall-south", makeQuad({-3, -2.6, 0}, {6, 0, 0}, {0, 0, 2.6}));
  addPart(s, "boxes", [] {
    TriangleMesh m = makeBox({1.55, -1.2, 0}, {1.95, -0.8, 0.45});
    m.append(makeBox({1.6, -1.15, 0.45}, {1.85, -0.9, 0.7}));
    m.append(makeBox({-1.4, -1.7, 0}, {-0.9, -1.3, 0.3}));
    return m;
  }());
}

}  // namespace

TriangleMesh uprightSubject(TriangleMesh m, double height_m, const std::string& source, bool z_up) {
  checkSubject(m, source);
  if (!std::isfinite(height_m) || height_m <= 0.05 || height_m > 3.0)
    throw InputError(std::string("--subject-height"),
                     "must be in (0.05, 3] m, got " + std::to_string(height_m));
  // +Y up to +z up, front (+z) to +y: (x, y, z) -> (-x, z, y) is a proper
  // rotation (determinant +1): Rx(+90) then Rz(180).
  if (!z_up) {
    Eigen::Matrix3d r;
    r << -1, 0, 0, 0, 0, 1, 0, 1, 0;
    m.transform(r, Vector3d::Zero());
  }
  const AxisBox b = m.bounds();
  const double h = b.size().z();
  if (!(h > 0)) throw InputError(source, "the subject mesh has no height");
  const double s = height_m / h;
  m.transform(Eigen::Matrix3d::Identity() * s,
              Vector3d(-s * b.center().x(), -s * b.center().y(), -s * b.min.z()));
  if (m.hasNormals()) m.computeVertexNormals();
  return m;
}

Scene buildScene(SceneKind kind, TriangleMesh subject, double head_height_m) {
  checkSubject(subject, "subject");
  Scene s;
  s.kind = kind;
  const AxisBox sb = subject.bounds();
  const double height = sb.size().z();
  const double half_w = 0.5 * std::max(sb.size().x(), 0.05);
  const double half_d = 0.5 * std::max(sb.size().y(), 0.05);
  double base_z = 0;
  if (kind == SceneKind::Table) {
    base_z = 0.75;
    s.support_z_m = base_z;
  } else {
    base_z = 1.25 - height;  // head top at 1.25 m
    s.support_z_m = base_z;
  }
  subject.transform(Eigen::Matrix3d::Identity(), Vector3d(0, 0, base_z - sb.min.z()));
  const double top_z = base_z + height;
  s.look_target = Vector3d(0, 0, top_z - 0.5 * std::min(head_height_m, height));
  // The camera a little above the head's centre, looking slightly down, as a
  // tripod on the robot would be set for this subject.
  s.sensor_height_m = s.look_target.z() + 0.08;
  addPart(s, "subject", std::move(subject));

  if (kind == SceneKind::Table) {
    TriangleMesh table = makeBox({-0.6, -0.4, 0.72}, {0.6, 0.4, 0.75});
    for (int i = 0; i < 4; ++i) {
      const double lx = (i & 1) ? 0.52 : -0.57;
      const double ly = (i & 2) ? 0.32 : -0.37;
      table.append(makeBox({lx, ly, 0}, {lx + 0.05, ly + 0.05, 0.72}));
    }
    addPart(s, "table", std::move(table));
    addChair(s, "chair", -1.55, 0.9, 0.46, -1, 0, 0.95);
  } else {
    const double seat_z = 0.46;
    // The person: a torso from the seat to the bust's base (overlapping it by
    // 1 cm so no gap shows), thighs forward on the seat, shins to the floor.
    TriangleMesh person = makeBox({-0.85 * half_w, -0.85 * half_d, seat_z},
                                  {0.85 * half_w, 0.85 * half_d, base_z + 0.01});
    person.append(makeBox({-0.17, 0.0, seat_z}, {-0.02, 0.45, seat_z + 0.14}));
    person.append(makeBox({0.02, 0.0, seat_z}, {0.17, 0.45, seat_z + 0.14}));
    person.append(makeBox({-0.16, 0.36, 0}, {-0.04, 0.48, seat_z}));
    person.append(makeBox({0.04, 0.36, 0}, {0.16, 0.48, seat_z}));
    addPart(s, "person", std::move(person));
    // The chair under the person, its back behind them (-y), lower than the shoulders.
    addChair(s, "chair", 0, -0.05, seat_z, 0, -1, std::min(base_z - 0.02, seat_z + 0.35));
  }
  addRoom(s);
  return s;
}

}  // namespace headscan::sim
