# Sessions on disk (docs/session-format.md): the writer, the reader of our
# own format and of TUM RGB-D sequences, and what later stages write back.
headscan_engine_stage(session
  SOURCES
    csv.cpp
    durable_file.cpp
    manifest.cpp
    records.cpp
    session_reader.cpp
    session_writer.cpp
    tum_reader.cpp
  DEPS headscan::engine_core nlohmann_json::nlohmann_json
  PRIVATE_DEPS headscan::engine_io Threads::Threads)
