# The side-by-side benchmark of issue 4: gl_bench.cpp built against Mesa's OSMesa
# (shade_gl_bench_mesa, pkg-config osmesa) and against libshadegl (shade_gl_bench_shade), the C++
# API harness ../cpp_harness.cpp (shade_cpp_bench) and the frame comparer (shade_image_diff).
# Two ways in: as its own project (`cmake -S bench/gl_harness`, what bench/compare.sh does), which
# pulls in this checkout's libraries, or through add_subdirectory from bench/CMakeLists.txt.
cmake_minimum_required(VERSION 3.25)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(shade_gl_harness LANGUAGES C CXX)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  # Only the libraries: shade and shadegl.
  set(SHADE_BUILD_TESTS OFF)
  set(SHADE_BUILD_APPS OFF)
  set(SHADE_BUILD_IO OFF)
  set(SHADE_BUILD_BENCH OFF)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../.. shade EXCLUDE_FROM_ALL)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(SHADE_BENCH_OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)

function(shade_bench_program name)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_include_directories(${name} SYSTEM PRIVATE ${STB_INCLUDE_DIR})
  if(TARGET shade_warnings)
    target_link_libraries(${name} PRIVATE shade_warnings)
  endif()
endfunction()

add_executable(shade_gl_bench_mesa gl_bench.cpp bench_scene.cpp)
target_link_libraries(shade_gl_bench_mesa PRIVATE PkgConfig::SHADE_BENCH_OSMESA)
shade_bench_program(shade_gl_bench_mesa)

add_executable(shade_image_diff image_diff.cpp)
shade_bench_program(shade_image_diff)

if(TARGET shadegl)
  add_executable(shade_gl_bench_shade gl_bench.cpp bench_scene.cpp)
  target_link_libraries(shade_gl_bench_shade PRIVATE shadegl)
  shade_bench_program(shade_gl_bench_shade)
endif()

if(TARGET shade)
  add_executable(shade_cpp_bench ${CMAKE_CURRENT_SOURCE_DIR}/../cpp_harness.cpp bench_scene.cpp)
  target_link_libraries(shade_cpp_bench PRIVATE shade)
  shade_bench_program(shade_cpp_bench)
endif()
