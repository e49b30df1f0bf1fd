# Print-ready busts: repair into one shell, scale to the printer, export,
# slice (PrusaSlicer's command line) and send to the printer host (libcurl).
headscan_engine_stage(print
  SOURCES
    export_3mf.cpp
    printable.cpp
    printer_profile.cpp
    process.cpp
    slicer.cpp
    upload.cpp
  DEPS headscan::engine_core nlohmann_json::nlohmann_json
  PRIVATE_DEPS CURL::libcurl headscan::engine_io headscan::engine_meshing TBB::tbb)
target_compile_definitions(headscan_engine_print PRIVATE
  HEADSCAN_PRINTERS_SOURCE_DIR="${PROJECT_SOURCE_DIR}/resources/printers")
