include(GoogleTest)

add_library(headscan_test_support STATIC support/test_support.cpp)
target_include_directories(headscan_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(headscan_test_support PRIVATE
  HEADSCAN_TEST_DATA_DIR="${HEADSCAN_DATA_DIR}"
  HEADSCAN_TEST_BUILD_DIR="${PROJECT_BINARY_DIR}"
  HEADSCAN_TEST_CLI="$<TARGET_FILE:headscan_front>")
target_link_libraries(headscan_test_support PUBLIC GTest::gtest)
add_dependencies(headscan_test_support headscan)

# One folder per layer, one test file per algorithm; each folder lists its files.
foreach(dir engine/core engine/io engine/session engine/meshing engine/subject engine/compare
            engine/fusion engine/selection engine/print engine/robot devices app widgets)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
