# Host unit tests (GoogleTest), one executable per file test_*.cpp, run by ctest. Each test links the
# libraries it uses (the table below); a test_*.cpp without a line in it stops the configuration.
# Test doubles shared by the tests (and the fuzz targets) are header-only, in test/support/.
find_package(GTest REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(glm REQUIRED)
include(GoogleTest)

#  test                            libraries it uses (besides GoogleTest)
set(test_app                       VrduinoApp SimulatedImu vr_sim vr_math)
set(test_app_9d                     VrduinoApp vr_sim vr_math Eigen3::Eigen)
set(test_app_magnetometer          VrduinoApp vr_sim)
set(test_app_magnetometer_calibration VrduinoApp vr_sim)
set(test_app_mpu9250               VrduinoApp vr_sim)
set(test_ak8963                    VrduinoApp Mpu9250 vr_sim)
set(test_calibration               Calibration)
set(test_cross_validation          vr_eval vr_sim)
set(test_cross_validation_9d       vr_eval vr_sim)
set(test_fast_orientation_math     OrientationMath BenchSamples BenchReference)
set(test_filters_registry          vr_filters)
set(test_fixed_point_kernels       OrientationMath BenchSamples BenchReference)
set(test_head_tracker              HeadTracker vr_math)
set(test_head_tracker_magnetometer HeadTracker vr_sim vr_metric vr_math)
set(test_head_tracker_sensitivity  HeadTracker vr_math)
set(test_host_arduino              vr_host_arduino vr_sim)
set(test_low_pass                  HeadTracker)
set(test_madgwick_reference        BenchReference)
set(test_mag_calibration           Calibration VrduinoApp)
set(test_mag_calibration_lines     VrduinoApp)
set(test_mag_fit_monitor           Calibration)
set(test_metric_broad              vr_metric)
set(test_mpu9250                   Mpu9250 vr_sim)
set(test_orientation_math          OrientationMath Eigen3::Eigen)
set(test_orientation_math_filters  OrientationMath Eigen3::Eigen)
set(test_orientation_math_theory   OrientationMath Eigen3::Eigen)
set(test_orientation_tracker       OrientationTracker vr_sim)
set(test_protocol                  SerialProtocol)
set(test_quaternion                Quaternion Eigen3::Eigen glm::glm)
set(test_quaternion_bad_input      Quaternion)
set(test_recording_reader          vr_recording)
set(test_self_test                 OrientationSelfTest)
set(test_sim_magnetometer          Mpu9250 vr_sim vr_math)
set(test_sim_motion                vr_sim)
set(test_sim_mpu9250               vr_sim)
set(test_sim_recording             vr_sim)
set(test_sim_sensor_model          vr_sim)
set(test_simulated_imu             SimulatedImu vr_sim)

file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${test_sources})
  get_filename_component(name ${src} NAME_WE)
  if(NOT DEFINED ${name})
    message(FATAL_ERROR "test/${name}.cpp has no line in the table of test/CMakeLists.txt: add "
                        "set(${name} <the libraries it uses>)")
  endif()
  add_executable(${name} ${src})
  vrduino_warnings(${name})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${${name}} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE VRDUINO_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endforeach()

# An unknown name on a library.properties depends= line stops the configuration with a clear message
# (cmake/VrduinoLibraryDepends.cmake); known names are returned in order.
add_test(NAME cmake_unknown_depends
         COMMAND ${CMAKE_COMMAND} -DCASE=unknown -DWORK=${CMAKE_CURRENT_BINARY_DIR}/depends-unknown
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/UnknownDepends.cmake)
# (CMake wraps the message's lines, hence [ \n]+ between words; "depends: " would mean it went on.)
set_tests_properties(cmake_unknown_depends PROPERTIES
  PASS_REGULAR_EXPRESSION "depends=[ \n]+names[ \n]+'Quaterion',[ \n]+which[ \n]+is[ \n]+not[ \n]+a[ \n]+library[ \n]+under[ \n]+lib/.*known:[ \n]+VrduinoInterfaces,[ \n]+Quaternion\\)"
  FAIL_REGULAR_EXPRESSION "depends: ")
add_test(NAME cmake_known_depends
         COMMAND ${CMAKE_COMMAND} -DCASE=known -DWORK=${CMAKE_CURRENT_BINARY_DIR}/depends-known
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/UnknownDepends.cmake)
set_tests_properties(cmake_known_depends PROPERTIES PASS_REGULAR_EXPRESSION "depends: VrduinoInterfaces;Quaternion")

# The scripts' command lines: --help shows the usage and none of the script's code
# (cmake/ScriptHelp.cmake); the usage names every part install-deps.sh accepts; fuzz.sh refuses
# a time of 0 (libFuzzer's -max_total_time=0 is "no limit") and times that are not whole numbers
# with a message and status 2, before it builds or fuzzes anything.
file(GLOB vrduino_scripts CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/scripts/*.sh)
foreach(script IN LISTS vrduino_scripts)
  get_filename_component(script_name ${script} NAME_WE)
  add_test(NAME script_help_${script_name}
           COMMAND ${CMAKE_COMMAND} -DSCRIPT=${script} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/ScriptHelp.cmake)
endforeach()
add_test(NAME script_install_deps_usage_parts COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/install-deps.sh --help)
set_tests_properties(script_install_deps_usage_parts PROPERTIES PASS_REGULAR_EXPRESSION
  "Usage: scripts/install-deps\\.sh \\[host\\|firmware\\|web\\|fuzz\\|run\\|all\\]")
foreach(bad "--seconds|0|zero|seconds[^\n]*'0'" "--minutes|0|zero|minutes[^\n]*'0'"
            "--minutes|abc|word|minutes[^\n]*'abc'" "--minutes|1.5|fraction|minutes[^\n]*'1\\.5'"
            "--seconds||missing|seconds[^\n]*''")
  string(REPLACE "|" ";" parts "${bad}")
  list(GET parts 0 option)
  list(GET parts 1 value)
  list(GET parts 2 label)
  list(GET parts 3 regex)
  string(SUBSTRING "${option}" 2 -1 unit)
  if(value STREQUAL "")
    set(args "${CMAKE_SOURCE_DIR}/scripts/fuzz.sh|${option}")
  else()
    set(args "${CMAKE_SOURCE_DIR}/scripts/fuzz.sh|${option}|${value}")
  endif()
  add_test(NAME script_fuzz_${unit}_${label}
           COMMAND ${CMAKE_COMMAND} -DTOOL=bash "-DARGS=${args}" -DEXPECT_RC=2
                   "-DSTDERR_REGEX=^fuzz: ${option} needs a whole number of ${regex}"
                   -P ${CMAKE_SOURCE_DIR}/tools/replay/RunTool.cmake)
  set_tests_properties(script_fuzz_${unit}_${label} PROPERTIES TIMEOUT 60)
endforeach()
