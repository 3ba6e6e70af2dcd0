find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB SHADE_TEST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/analytic/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/property/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/golden/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_executable(shade_tests ${SHADE_TEST_SOURCES})
target_include_directories(shade_tests PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR} ${STB_INCLUDE_DIR})
target_link_libraries(shade_tests PRIVATE shade GTest::gtest GTest::gtest_main shade_warnings)
target_compile_definitions(shade_tests PRIVATE
  SHADE_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden/images"
  SHADE_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/test-output")
gtest_discover_tests(shade_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
