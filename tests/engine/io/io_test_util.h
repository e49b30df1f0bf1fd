#pragma once
// Helpers for the engine/io tests: files written from strings or bytes, meshes
// built in code, and an assertion on the text of an InputError.

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "engine/core/error.h"
#include "engine/core/mesh.h"

namespace headscan::test {

inline void writeBytes(const std::filesystem::path& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  ASSERT_TRUE(out.good()) << file;
}

inline std::string readBytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

template <typename T>
void appendRaw(std::string& out, T v, bool bigEndian = false) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (bigEndian)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i)
      std::swap(b[i], b[sizeof(T) - 1 - i]);
  out.append(b, sizeof(T));
}

/// The unit cube [0,1]^3 as 12 outward-facing triangles over 8 vertices.
inline TriangleMesh unitCube() {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back(static_cast<float>(i & 1), static_cast<float>((i >> 1) & 1),
                            static_cast<float>((i >> 2) & 1));
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.faces.emplace_back(q[0], q[1], q[2]);
    m.faces.emplace_back(q[0], q[2], q[3]);
  }
  return m;
}

/// True when both meshes list the same triangles (corner positions, in order)
/// in the same order, whatever their vertex numbering: what STL keeps.
inline bool sameTriangles(const TriangleMesh& a, const TriangleMesh& b, float scale = 1.0f) {
  if (a.faces.size() != b.faces.size()) return false;
  for (std::size_t f = 0; f < a.faces.size(); ++f)
    for (int k = 0; k < 3; ++k)
      if (a.vertices[a.faces[f][k]] != b.vertices[b.faces[f][k]] * scale) return false;
  return true;
}

/// Expects `fn` to throw InputError whose text names `file` and contains `what`.
inline void expectInputError(const std::function<void()>& fn, const std::filesystem::path& file,
                             const std::string& what) {
  try {
    fn();
    ADD_FAILURE() << "no InputError for " << file << " (expected '" << what << "')";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(file.string()), std::string::npos)
        << "message does not name the file: " << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << "expected '" << what << "' in: " << msg;
  }
}

}  // namespace headscan::test
