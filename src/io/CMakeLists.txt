# shade_io: model import through Assimp (meshes, materials, lights, cameras), the default light
# rig and auto-framing, JSON scene files, and the guards that make hostile files fail cleanly
# (Assimp's assertion handler, header pre-checks, a memory limit, an isolated worker process).
find_package(assimp REQUIRED)
find_package(nlohmann_json 3.2 REQUIRED)

file(GLOB SHADE_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(shade_io STATIC ${SHADE_IO_SOURCES})
add_library(shade::io ALIAS shade_io)
# Clients include "io/import.hpp" and friends.
target_include_directories(shade_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_include_directories(shade_io SYSTEM PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(shade_io
  PUBLIC shade
  PRIVATE assimp::assimp nlohmann_json::nlohmann_json $<BUILD_INTERFACE:shade_warnings>)
