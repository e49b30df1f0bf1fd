# Helpers that give every headscan target the same flags.

# Warnings on for our code; third-party headers come in as SYSTEM includes
# (imported targets) so their warnings never fail the build.
function(headscan_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
  if(HEADSCAN_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# headscan_engine_stage(<stage> SOURCES ... [DEPS ...] [PRIVATE_DEPS ...])
# One static library per engine stage, headscan_engine_<stage>, alias
# headscan::engine_<stage>; headscan::engine links them all.
function(headscan_engine_stage stage)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  set(target headscan_engine_${stage})
  add_library(${target} STATIC ${ARG_SOURCES})
  add_library(headscan::engine_${stage} ALIAS ${target})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  headscan_set_warnings(${target})
  set_property(GLOBAL APPEND PROPERTY HEADSCAN_ENGINE_STAGES ${target})
endfunction()

# headscan_test(<name> SOURCES ... DEPS ...): one GoogleTest executable,
# registered with CTest test by test. Tests find ../shared/data through
# HEADSCAN_DATA_DIR and write scratch files under the build tree.
function(headscan_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} headscan_test_support GTest::gtest GTest::gtest_main)
  headscan_set_warnings(${name})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST
    PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "${ARG_LABELS}")
endfunction()
