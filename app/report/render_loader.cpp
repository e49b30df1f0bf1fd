// renderDistanceViews: finds the VTK view module (render_module.h says why it
// is one), opens it on first use and hands it the coloured mesh.

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <mutex>

#include "app/report/compare_report.h"
#include "app/report/render_module.h"
#include "engine/core/error.h"

namespace headscan::report {

namespace fs = std::filesystem;

namespace {

using Entry = int (*)(const RenderViewsRequest*, RenderViewsResult*);

constexpr const char* kModuleName = "headscan_report_views.so";

fs::path executableDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

}  // namespace

std::vector<fs::path> renderModuleCandidates() {
  std::vector<fs::path> out;
  // An explicit choice is the only one: a wrong path must not silently fall back.
  if (const char* env = std::getenv("HEADSCAN_REPORT_MODULE"); env && *env) return {env};
  if (const fs::path dir = executableDir(); !dir.empty()) {
    out.push_back(dir / kModuleName);                                     // build tree: app/
    out.push_back(dir.parent_path() / "lib" / "headscan" / kModuleName);  // installed: bin/../lib
  }
#ifdef HEADSCAN_REPORT_MODULE_BUILD_PATH
  // Executables elsewhere in the build tree (tests, benchmarks) find the one it built.
  out.emplace_back(HEADSCAN_REPORT_MODULE_BUILD_PATH);
#endif
  return out;
}

namespace {

struct Module {
  Entry entry = nullptr;
  std::string error;  // why there is no entry
};

// Opened once per process and never closed: VTK registers factories and
// atexit handlers that must outlive every render.
const Module& module() {
  static const Module loaded = [] {
    Module m;
    std::string tried;
    for (const fs::path& candidate : renderModuleCandidates()) {
      std::error_code ec;
      if (!fs::is_regular_file(candidate, ec)) {
        tried += (tried.empty() ? "" : ", ") + candidate.string();
        continue;
      }
      void* handle = dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (!handle) {
        const char* why = dlerror();
        m.error = candidate.string() + " cannot be loaded: " + (why ? why : "unknown reason");
        return m;
      }
      m.entry = reinterpret_cast<Entry>(dlsym(handle, "headscan_render_distance_views"));
      if (!m.entry)
        m.error = candidate.string() + " has no entry point headscan_render_distance_views";
      return m;
    }
    m.error = std::string("the view renderer ") + kModuleName + " was not found (looked at " +
              tried + "; HEADSCAN_REPORT_MODULE may name it)";
    return m;
  }();
  return loaded;
}

}  // namespace

std::vector<fs::path> renderDistanceViews(const TriangleMesh& mesh,
                                          const compare::ColourRange& range_mm, const fs::path& dir,
                                          const CompareReportOptions& options) {
  // VTK's X window would abort the process without a display: check before
  // loading a hundred libraries for nothing.
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) return {};
  const Module& m = module();
  if (!m.entry) throw InputError(std::string("report views"), m.error);

  RenderViewsRequest request;
  request.mesh = &mesh;
  request.range_lo_mm = range_mm.lo;
  request.range_hi_mm = range_mm.hi;
  request.colour_percentile = options.colour_percentile;
  const int n = 256;
  request.lut_rgb.resize(3 * n);
  for (int i = 0; i < n; ++i) {
    const double v = range_mm.lo + (range_mm.hi - range_mm.lo) * i / (n - 1);
    const Rgb8 c = compare::distanceColour(v, range_mm.lo, range_mm.hi);
    for (int k = 0; k < 3; ++k)
      request.lut_rgb[3 * i + k] = c[k];
  }
  request.dir = dir.string();
  request.name_a = options.name_a;
  request.name_b = options.name_b;
  request.image_size = options.image_size;
  request.up_axis = options.up_axis;
  RenderViewsResult result;
  // VTK's pipeline is not safe to run from two threads at once.
  static std::mutex render_mutex;
  const std::lock_guard<std::mutex> lock(render_mutex);
  const int status = m.entry(&request, &result);
  if (status == 2)
    throw InputError(std::string("report views"),
                     "the view renderer module is from another build (interface version)");
  if (status != 0) throw InputError(std::string("report views"), result.error);
  std::vector<fs::path> files(result.files.begin(), result.files.end());
  return files;
}

}  // namespace headscan::report
