// 3MF export: the package read back (ZIP structure, CRC-32, the OPC parts,
// the model in millimetres) and PrusaSlicer's --info on it.

#include "engine/print/export_3mf.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <string>

#include "engine/core/error.h"
#include "tests/support/test_support.h"

namespace headscan {
namespace {

// A 20 mm cube (in metres), outward-oriented.
TriangleMesh cube() {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back(0.02 * (i & 1), 0.02 * ((i >> 1) & 1), 0.02 * ((i >> 2) & 1));
  const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                        {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& t : f)
    m.faces.push_back(Vec3i(t[0], t[1], t[2]));
  return m;
}

std::uint32_t u16(const std::string& b, std::size_t at) {
  return static_cast<unsigned char>(b[at]) | (static_cast<unsigned char>(b[at + 1]) << 8);
}
std::uint32_t u32(const std::string& b, std::size_t at) {
  return u16(b, at) | (u16(b, at + 2) << 16);
}

// The stored entries of a ZIP by name, CRCs checked.
std::map<std::string, std::string> readZip(const std::string& z) {
  std::map<std::string, std::string> out;
  const std::size_t eocd = z.rfind(std::string("PK\x05\x06", 4));
  EXPECT_NE(eocd, std::string::npos);
  if (eocd == std::string::npos) return out;
  const std::uint32_t n = u16(z, eocd + 10);
  std::size_t cd = u32(z, eocd + 16);
  for (std::uint32_t i = 0; i < n; ++i) {
    EXPECT_EQ(u32(z, cd), 0x02014b50u);
    EXPECT_EQ(u16(z, cd + 10), 0u);  // stored
    const std::uint32_t crc = u32(z, cd + 16), size = u32(z, cd + 20);
    const std::uint32_t nameLen = u16(z, cd + 28), extra = u16(z, cd + 30),
                        comment = u16(z, cd + 32);
    const std::size_t local = u32(z, cd + 42);
    const std::string name = z.substr(cd + 46, nameLen);
    EXPECT_EQ(u32(z, local), 0x04034b50u);
    const std::size_t data = local + 30 + u16(z, local + 26) + u16(z, local + 28);
    const std::string bytes = z.substr(data, size);
    EXPECT_EQ(crc32(bytes.data(), bytes.size()), crc) << name;
    out[name] = bytes;
    cd += 46 + nameLen + extra + comment;
  }
  return out;
}

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1))
    ++n;
  return n;
}

TEST(Export3mf, Crc32KnownValue) {
  const char* s = "123456789";  // the check value of CRC-32/ISO-HDLC
  EXPECT_EQ(crc32(s, std::strlen(s)), 0xCBF43926u);
  EXPECT_EQ(crc32(s + 4, 5, crc32(s, 4)), 0xCBF43926u);  // continued
}

TEST(Export3mf, PackageReadsBackAndPrusaSlicerTakesIt) {
  const auto dir = test::scratchDir("export_3mf");
  const auto file = dir / "cube.3mf";
  write3mf(file, cube());
  std::ifstream in(file, std::ios::binary);
  const std::string z((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto parts = readZip(z);
  ASSERT_EQ(parts.size(), 3u);
  ASSERT_TRUE(parts.count("[Content_Types].xml"));
  ASSERT_TRUE(parts.count("_rels/.rels"));
  ASSERT_TRUE(parts.count("3D/3dmodel.model"));
  EXPECT_NE(parts.at("_rels/.rels").find("Target=\"/3D/3dmodel.model\""), std::string::npos);
  const std::string& model = parts.at("3D/3dmodel.model");
  EXPECT_NE(model.find("unit=\"millimeter\""), std::string::npos);
  EXPECT_EQ(count(model, "<vertex "), 8u);
  EXPECT_EQ(count(model, "<triangle "), 12u);
  EXPECT_NE(model.find("x=\"20\""), std::string::npos);  // metres * 1000

  FILE* p = ::popen(("prusa-slicer --info '" + file.string() + "' 2>&1").c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string info;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p))
    info += buf;
  const int rc = ::pclose(p);
  ASSERT_EQ(rc, 0) << "prusa-slicer --info failed (scripts/install-deps installs it): " << info;
  EXPECT_NE(info.find("manifold = yes"), std::string::npos) << info;
  EXPECT_NE(info.find("number_of_facets = 12"), std::string::npos) << info;
  EXPECT_NE(info.find("size_x = 20.0"), std::string::npos) << info;
}

TEST(Export3mf, BadMeshesAreRefusedAndLeaveNoFile) {
  const auto dir = test::scratchDir("export_3mf_bad");
  EXPECT_THROW(write3mf(dir / "empty.3mf", TriangleMesh()), InputError);
  TriangleMesh m = cube();
  m.faces[3][1] = 99;
  try {
    write3mf(dir / "bad.3mf", m);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.3mf"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.3mf"));
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.3mf.part"));
}

}  // namespace
}  // namespace headscan
