# Host unit tests (GoogleTest), one executable per file test_*.cpp, run by ctest.
find_package(GTest REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(glm REQUIRED)
include(GoogleTest)

# Host-only libraries (simulators, recording reader, ...) register themselves in this property.
get_property(host_libraries GLOBAL PROPERTY VRDUINO_HOST_LIBRARIES)

file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${test_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  vrduino_warnings(${name})
  target_link_libraries(${name} PRIVATE ${VRDUINO_LIBRARIES} ${host_libraries} GTest::gtest_main Eigen3::Eigen glm::glm)
  target_compile_definitions(${name} PRIVATE VRDUINO_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endforeach()
