# libFuzzer harnesses (HEADSCAN_BUILD_FUZZERS=ON, clang only). Not part of the
# test suite: bench/fuzz/run_fuzzers.sh configures a separate build with
# -fsanitize=fuzzer-no-link,address,undefined on every target (so the engine
# code is instrumented for coverage and checked), builds these, generates the
# seed corpora (make_seeds.py) and runs each harness for a set time.

# One harness: libFuzzer's main, ASan and UBSan (every UB check fatal, so a
# finding stops the run and leaves its input behind).
function(headscan_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  target_compile_options(${name} PRIVATE -Wall -Wextra -Werror
    -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  set_property(GLOBAL APPEND PROPERTY HEADSCAN_FUZZERS ${name})
endfunction()

headscan_fuzzer(fuzz_ply SOURCES fuzz_ply.cpp DEPS headscan::engine_io)
headscan_fuzzer(fuzz_obj SOURCES fuzz_obj.cpp DEPS headscan::engine_io)
headscan_fuzzer(fuzz_stl SOURCES fuzz_stl.cpp DEPS headscan::engine_io)
headscan_fuzzer(fuzz_off SOURCES fuzz_off.cpp DEPS headscan::engine_io)
headscan_fuzzer(fuzz_pcd SOURCES fuzz_pcd.cpp DEPS headscan::engine_io)
headscan_fuzzer(fuzz_manifest SOURCES fuzz_manifest.cpp DEPS headscan::engine_session)
headscan_fuzzer(fuzz_session SOURCES fuzz_session.cpp DEPS headscan::engine_session headscan::engine_io)
headscan_fuzzer(fuzz_tum SOURCES fuzz_tum.cpp DEPS headscan::engine_session headscan::engine_io)

# The Arduino board's protocol decoder, where devices/arduino is in the tree.
if(TARGET headscan::devices_arduino)
  headscan_fuzzer(fuzz_protocol SOURCES fuzz_protocol.cpp DEPS headscan::devices_arduino)
endif()

get_property(fuzzers GLOBAL PROPERTY HEADSCAN_FUZZERS)
add_custom_target(headscan_fuzzers DEPENDS ${fuzzers})
