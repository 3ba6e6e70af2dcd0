# Benchmarks (outside ctest's timing; CI runs them once, briefly, so they keep building).
find_package(benchmark REQUIRED)
add_executable(shade_bench_stages bench_stages.cpp)
target_include_directories(shade_bench_stages PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(shade_bench_stages PRIVATE shade benchmark::benchmark benchmark::benchmark_main shade_warnings)
set_target_properties(shade_bench_stages PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# The side-by-side harness of issue 4 (bench/gl_harness): gl_bench against Mesa's OSMesa and
# against libshadegl, the C++ API harness, the frame comparer; bench/compare.sh runs them.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gl_harness/CMakeLists.txt)
  add_subdirectory(gl_harness)
endif()
