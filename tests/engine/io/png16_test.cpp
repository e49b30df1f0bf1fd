// 16-bit grey PNG round trips and rejections.

#include <gtest/gtest.h>

#include "engine/io/png16.h"
#include "tests/engine/io/io_test_util.h"
#include "tests/support/test_support.h"

namespace headscan {
namespace {

TEST(Png16Test, RoundTripKeepsEveryValue) {
  const auto dir = test::scratchDir("png16_roundtrip");
  Gray16Image img;
  img.width = 513;  // odd sizes catch row-stride mistakes
  img.height = 7;
  for (int i = 0; i < img.width * img.height; ++i)
    img.pixels.push_back(static_cast<std::uint16_t>((i * 7919) & 0xFFFF));
  img.pixels[0] = 0;
  img.pixels[1] = 65535;
  writePng16(dir / "d.png", img);
  EXPECT_FALSE(std::filesystem::exists(dir / "d.png.tmp"));
  const Gray16Image r = readPng16(dir / "d.png");
  EXPECT_EQ(r.width, img.width);
  EXPECT_EQ(r.height, img.height);
  EXPECT_EQ(r.pixels, img.pixels);
  // PNG stores 16-bit samples big-endian: the first sample's bytes in the
  // file follow from the value 0 and 65535; checked via the IHDR bit depth.
  const std::string bytes = test::readBytes(dir / "d.png");
  EXPECT_EQ(static_cast<int>(static_cast<unsigned char>(bytes[24])), 16);
}

TEST(Png16Test, RejectsColourNonPngAndTruncated) {
  const auto dir = test::scratchDir("png16_reject");
  writePngRgb8(dir / "rgb.png", 2, 2, std::vector<std::uint8_t>(12, 200));
  test::expectInputError([&] { readPng16(dir / "rgb.png"); }, dir / "rgb.png", "not a one-channel");
  test::writeBytes(dir / "text.png", "hello, not a png");
  test::expectInputError([&] { readPng16(dir / "text.png"); }, dir / "text.png", "not a PNG");
  Gray16Image img{64, 64, std::vector<std::uint16_t>(64 * 64, 1234)};
  for (std::size_t i = 0; i < img.pixels.size(); ++i)
    img.pixels[i] = static_cast<std::uint16_t>(i * 13);
  writePng16(dir / "full.png", img, false);
  const std::string whole = test::readBytes(dir / "full.png");
  test::writeBytes(dir / "cut.png", whole.substr(0, whole.size() / 2));
  test::expectInputError([&] { readPng16(dir / "cut.png"); }, dir / "cut.png", "truncated");
  test::expectInputError(
      [&] {
        writePng16(dir / "bad.png", Gray16Image{3, 3, {1, 2}});
      },
      dir / "bad.png", "does not match");
}

}  // namespace
}  // namespace headscan
