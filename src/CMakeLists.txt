# The core library: every stage folder of DESIGN.md, one static library `shade`.
set(SHADE_STAGES core lighting vertex clip setup bin raster fragment framebuffer pipeline scene)
set(SHADE_SOURCES)
foreach(stage ${SHADE_STAGES})
  file(GLOB stage_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/*.cpp)
  list(APPEND SHADE_SOURCES ${stage_sources})
endforeach()

add_library(shade STATIC ${SHADE_SOURCES})
add_library(shade::shade ALIAS shade)
target_include_directories(shade
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${STB_INCLUDE_DIR})
target_link_libraries(shade PUBLIC glm::glm Threads::Threads PRIVATE $<BUILD_INTERFACE:shade_warnings>)
if(SHADE_SIMD)
  target_compile_definitions(shade PRIVATE SHADE_SIMD=1)
endif()

# The OpenGL 1.x layer over the C++ API (libshadegl, shared and static).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gl/CMakeLists.txt)
  add_subdirectory(gl)
endif()
# Model import (Assimp), scene files.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/io/CMakeLists.txt)
  add_subdirectory(io)
endif()
