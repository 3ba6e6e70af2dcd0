# libshadegl: the OpenGL 1.1 fixed-function API and the OSMesa context over the shade C++ API,
# shared (libshadegl.so) and static (libshadegl.a). It compiles against the system's
# <GL/gl.h> and <GL/osmesa.h> (libgl-dev, libosmesa6-dev: headers only, no Mesa library is
# linked) and exports only the gl* and OSMesa* names (hidden visibility + exports.map).
find_path(SHADE_GL_INCLUDE_DIR GL/osmesa.h REQUIRED)
if(NOT DEFINED shade_VERSION)
  set(shade_VERSION ${PROJECT_VERSION})
endif()

file(GLOB SHADE_GL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(SHADE_GL_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../..)

# One set of objects for both libraries, compiled position-independent with hidden symbols.
add_library(shadegl_objects OBJECT ${SHADE_GL_SOURCES})
target_include_directories(shadegl_objects PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${SHADE_GL_INCLUDE_DIR})
target_link_libraries(shadegl_objects PRIVATE shade shade_warnings)
target_compile_definitions(shadegl_objects PRIVATE SHADE_VERSION_STRING="${shade_VERSION}")
set_target_properties(shadegl_objects PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON POSITION_INDEPENDENT_CODE ON)

add_library(shadegl SHARED $<TARGET_OBJECTS:shadegl_objects>)
target_link_libraries(shadegl PRIVATE shade)
target_link_options(shadegl PRIVATE
  "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map" "LINKER:--no-undefined")
target_include_directories(shadegl INTERFACE
  $<BUILD_INTERFACE:${SHADE_GL_ROOT}/include> $<INSTALL_INTERFACE:include>)
set_target_properties(shadegl PROPERTIES
  VERSION ${shade_VERSION} SOVERSION 0 EXPORT_NAME gl
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)

add_library(shadegl_static STATIC $<TARGET_OBJECTS:shadegl_objects>)
target_link_libraries(shadegl_static PUBLIC shade)
target_include_directories(shadegl_static INTERFACE
  $<BUILD_INTERFACE:${SHADE_GL_ROOT}/include> $<INSTALL_INTERFACE:include>)
set_target_properties(shadegl_static PROPERTIES OUTPUT_NAME shadegl EXPORT_NAME gl_static)

add_library(shade::gl ALIAS shadegl)
add_library(shade::gl_static ALIAS shadegl_static)
