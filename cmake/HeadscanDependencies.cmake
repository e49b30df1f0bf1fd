# Finds every third-party package; a missing one stops configuration with the
# Debian package to install (scripts/install-deps installs them all).

macro(headscan_require found_var debian_package what)
  if(NOT ${found_var})
    message(FATAL_ERROR
      "headscan: ${what} not found. Install the Debian package '${debian_package}' "
      "(or run scripts/install-deps, which installs everything headscan needs).")
  endif()
endmacro()

find_package(Threads REQUIRED)

find_package(Eigen3 3.3 QUIET NO_MODULE)
headscan_require(Eigen3_FOUND libeigen3-dev "Eigen 3")

find_package(nlohmann_json 3 QUIET)
headscan_require(nlohmann_json_FOUND nlohmann-json3-dev "nlohmann JSON")

find_package(CLI11 QUIET)
headscan_require(CLI11_FOUND libcli11-dev "CLI11")

find_package(PNG QUIET)
headscan_require(PNG_FOUND libpng-dev "libpng")

find_package(TBB QUIET)
headscan_require(TBB_FOUND libtbb-dev "oneTBB")

find_package(embree 3 QUIET)
headscan_require(embree_FOUND libembree-dev "Embree 3")

find_package(assimp QUIET)
headscan_require(assimp_FOUND libassimp-dev "assimp")

find_package(OpenCV 4 QUIET COMPONENTS core imgproc rgbd)
headscan_require(OpenCV_FOUND "libopencv-dev libopencv-contrib-dev" "OpenCV 4 (core, imgproc, rgbd)")

# PCL pulls in VTK; the MPI lookup first avoids Debian VTK 9.1's MPI::MPI_C error.
find_package(MPI QUIET COMPONENTS C)
find_package(PCL 1.12 QUIET COMPONENTS common io kdtree search sample_consensus segmentation surface filters)
headscan_require(PCL_FOUND libpcl-dev "PCL (io, segmentation, surface)")

find_package(CURL QUIET)
headscan_require(CURL_FOUND libcurl4-openssl-dev "libcurl")

find_package(PkgConfig QUIET)
headscan_require(PKG_CONFIG_FOUND pkg-config "pkg-config")
pkg_check_modules(LIBUSB QUIET IMPORTED_TARGET libusb-1.0)
headscan_require(LIBUSB_FOUND libusb-1.0-0-dev "libusb 1.0")
pkg_check_modules(HEADSCAN_OPENNI2 QUIET IMPORTED_TARGET libopenni2)
headscan_require(HEADSCAN_OPENNI2_FOUND libopenni2-dev "OpenNI2 (depth cameras: Kinect v1, Asus Xtion, Orbbec)")
# Kinect v2: optional. libfreenect2 is not packaged by Debian; docs/recording.md
# says how to build it. Without it, `--camera kinect2` says so and how to get it.
option(HEADSCAN_WITH_KINECT2 "Use libfreenect2 for the Kinect v2 when it is found" ON)
set(HEADSCAN_HAVE_FREENECT2 OFF)
if(HEADSCAN_WITH_KINECT2)
  find_package(freenect2 QUIET)
  if(freenect2_FOUND)
    set(HEADSCAN_HAVE_FREENECT2 ON)
    message(STATUS "headscan: Kinect v2 support with libfreenect2 ${freenect2_VERSION}")
  else()
    message(STATUS "headscan: libfreenect2 not found, building without Kinect v2 support "
                   "(docs/recording.md: build it and pass -Dfreenect2_DIR=<prefix>/lib/cmake/freenect2)")
  endif()
endif()

if(HEADSCAN_BUILD_GUI)
  find_package(Qt5 5.15 QUIET COMPONENTS Core Gui Widgets Concurrent Test LinguistTools)
  headscan_require(Qt5_FOUND "qtbase5-dev qttools5-dev" "Qt 5.15 (Widgets, Concurrent, Test, Linguist)")
  find_package(VTK 9 QUIET COMPONENTS GUISupportQt RenderingOpenGL2 RenderingCore
               InteractionStyle RenderingAnnotation FiltersCore IOImage)
  headscan_require(VTK_FOUND "libvtk9-dev libvtk9-qt-dev" "VTK 9 with Qt support")
endif()

if(HEADSCAN_BUILD_TESTS)
  find_package(GTest QUIET)
  headscan_require(GTest_FOUND "libgtest-dev libgmock-dev" "GoogleTest")
endif()
if(HEADSCAN_BUILD_BENCH)
  find_package(benchmark QUIET)
  headscan_require(benchmark_FOUND libbenchmark-dev "Google Benchmark")
endif()
