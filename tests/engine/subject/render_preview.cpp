// headscan_render_preview: renders the procedural bust (or any seed of it)
// from a few directions into one PNG, with a small z-buffer rasteriser, so a
// person can look at the subject (docs/images/, and while refining shapes).
//
//   headscan_render_preview OUT.png [seed] [voxel_m] [height_px] [head]
//
// With `head`, the views frame the head alone.

#include <png.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "engine/subject/procedural_bust.h"

namespace {

using namespace headscan;

struct Image {
  int w, h;
  std::vector<unsigned char> rgb;
  std::vector<float> depth;
};

/// Orthographic view: the camera looks along `forward` with `up` up; the
/// mesh fills the tile [x0, x0 + size) of the image.
void renderView(const TriangleMesh& mesh, const Eigen::Vector3d& forward, Image& img, int x0,
                int size, const AxisBox& box) {
  const Eigen::Vector3d f = forward.normalized();
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d right = f.cross(up).normalized();
  const Eigen::Vector3d u2 = right.cross(f);
  const Eigen::Vector3d c = box.center();
  const double extent = 1.05 * box.diagonal() / 2;
  const double scale = size / (2 * extent);
  auto project = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d q = p - c;
    return Eigen::Vector3d(x0 + size / 2.0 + scale * q.dot(right), img.h / 2.0 - scale * q.dot(u2),
                           q.dot(f));
  };
  // Light from the viewer's upper left, a little fill from the right.
  const Eigen::Vector3d light = (-f - 0.6 * right + 0.8 * u2).normalized();
  const Eigen::Vector3d fill = (-f + 0.8 * right).normalized();
  for (const auto& tri : mesh.faces) {
    Eigen::Vector3d p[3], n[3];
    for (int k = 0; k < 3; ++k) {
      p[k] = project(mesh.vertices[tri[k]].cast<double>());
      n[k] = mesh.hasNormals() ? Eigen::Vector3d(mesh.normals[tri[k]].cast<double>())
                               : Eigen::Vector3d::Zero();
    }
    const double area = (p[1].x() - p[0].x()) * (p[2].y() - p[0].y()) -
                        (p[2].x() - p[0].x()) * (p[1].y() - p[0].y());
    if (area == 0) continue;
    const int minx = std::max(x0, int(std::floor(std::min({p[0].x(), p[1].x(), p[2].x()}))));
    const int maxx =
        std::min(x0 + size - 1, int(std::ceil(std::max({p[0].x(), p[1].x(), p[2].x()}))));
    const int miny = std::max(0, int(std::floor(std::min({p[0].y(), p[1].y(), p[2].y()}))));
    const int maxy = std::min(img.h - 1, int(std::ceil(std::max({p[0].y(), p[1].y(), p[2].y()}))));
    for (int y = miny; y <= maxy; ++y)
      for (int x = minx; x <= maxx; ++x) {
        const double px = x + 0.5, py = y + 0.5;
        double b[3];
        for (int k = 0; k < 3; ++k) {
          const Eigen::Vector3d& a = p[(k + 1) % 3];
          const Eigen::Vector3d& bb = p[(k + 2) % 3];
          b[k] = ((bb.x() - a.x()) * (py - a.y()) - (px - a.x()) * (bb.y() - a.y())) / area;
        }
        if (b[0] < 0 || b[1] < 0 || b[2] < 0) continue;
        const double z = b[0] * p[0].z() + b[1] * p[1].z() + b[2] * p[2].z();
        const std::size_t i = static_cast<std::size_t>(y) * img.w + x;
        if (z >= img.depth[i]) continue;
        img.depth[i] = static_cast<float>(z);
        Eigen::Vector3d nn = b[0] * n[0] + b[1] * n[1] + b[2] * n[2];
        if (nn.norm() == 0) continue;
        nn.normalize();
        const double shade =
            0.12 + 0.75 * std::max(0.0, nn.dot(light)) + 0.2 * std::max(0.0, nn.dot(fill));
        const double base[3] = {232, 196, 170};
        for (int ch = 0; ch < 3; ++ch)
          img.rgb[3 * i + ch] =
              static_cast<unsigned char>(std::clamp(base[ch] * shade, 0.0, 255.0));
      }
  }
}

bool writePng(const std::string& file, const Image& img) {
  FILE* fp = std::fopen(file.c_str(), "wb");
  if (!fp) return false;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(fp);
    return false;
  }
  png_init_io(png, fp);
  png_set_IHDR(png, info, img.w, img.h, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < img.h; ++y)
    png_write_row(png, const_cast<png_bytep>(&img.rgb[static_cast<std::size_t>(y) * img.w * 3]));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(fp);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s OUT.png [seed] [voxel_m] [height_px]\n", argv[0]);
    return 2;
  }
  BustParams params;
  if (argc > 2) params.seed = static_cast<std::uint32_t>(std::stoul(argv[2]));
  if (argc > 3) params.voxel_m = std::stod(argv[3]);
  const int size = argc > 4 ? std::stoi(argv[4]) : 400;
  const TriangleMesh mesh = makeProceduralBust(params);
  AxisBox box = mesh.bounds();
  if (argc > 5 && std::string(argv[5]) == "head") {
    const BustLandmarks l = bustLandmarks(params);
    box = AxisBox();
    box.extend(Eigen::Vector3d(-0.08, -0.08, l.chin.z() - 0.01));
    box.extend(Eigen::Vector3d(0.08, 0.08, l.crown.z() + 0.01));
  }
  const std::vector<Eigen::Vector3d> views = {
      {0, -1, 0}, {-1, -1, 0}, {-1, 0, 0}, {-1, -1, -0.8}, {0, 1, 0}};
  Image img{size * int(views.size()), size, {}, {}};
  img.rgb.assign(static_cast<std::size_t>(img.w) * img.h * 3, 255);
  img.depth.assign(static_cast<std::size_t>(img.w) * img.h, std::numeric_limits<float>::infinity());
  for (std::size_t v = 0; v < views.size(); ++v)
    renderView(mesh, views[v], img, int(v) * size, size, box);
  if (!writePng(argv[1], img)) {
    std::fprintf(stderr, "cannot write %s\n", argv[1]);
    return 1;
  }
  std::printf("%s: %zu vertices, %zu faces, size %.1f x %.1f x %.1f mm\n", argv[1],
              mesh.vertices.size(), mesh.faces.size(), 1000 * box.size().x(), 1000 * box.size().y(),
              1000 * box.size().z());
  return 0;
}
