# build/vrduino-sim: the virtual VRduino — the real sketch (vrduino/vrduino.ino + vrduino/src/ + the
# lib/ libraries) compiled for the host against host/arduino, driven by the simulated MPU-9250 of
# host/sim.
set(sim_sketch_dir ${CMAKE_SOURCE_DIR}/vrduino)
set(sim_sketch_name vrduino)

# The .ino compiled as C++ after Arduino.h, as the Arduino IDE does (without its generated
# prototypes: the sketch declares what it uses before using it).
set(sim_sketch_ino_path ${sim_sketch_dir}/${sim_sketch_name}.ino)
set(sim_wrapper ${CMAKE_CURRENT_BINARY_DIR}/${sim_sketch_name}.ino.cpp)
file(WRITE ${sim_wrapper}.in "// Generated: the sketch compiled as C++, as the Arduino IDE does.\n#include <Arduino.h>\n#line 1 \"${sim_sketch_ino_path}\"\n#include \"${sim_sketch_ino_path}\"\n")
configure_file(${sim_wrapper}.in ${sim_wrapper} COPYONLY)
set_source_files_properties(${sim_wrapper} PROPERTIES OBJECT_DEPENDS ${sim_sketch_ino_path})
file(GLOB_RECURSE sim_sketch_sources CONFIGURE_DEPENDS ${sim_sketch_dir}/src/*.cpp)

# A virtual board: the sketch's code (its generated wrapper and src/) as the board sees it —
# Teensyduino's macros for a Teensy 3.2 (but not __MK20DX256__, which would select target-only code)
# and VRDUINO_VIRTUAL_BOARD — linked with the simulator's main program.
function(vrduino_add_virtual_board name wrapper)
  add_library(${name}_sketch OBJECT ${wrapper} ${sim_sketch_sources})
  target_include_directories(${name}_sketch PRIVATE ${sim_sketch_dir})
  target_compile_definitions(${name}_sketch PRIVATE ARDUINO=10819 TEENSYDUINO=158 ARDUINO_TEENSY32
                             F_CPU=72000000 VRDUINO_VIRTUAL_BOARD=1)
  target_link_libraries(${name}_sketch PRIVATE vr_host_arduino ${VRDUINO_LIBRARIES})
  vrduino_warnings(${name}_sketch)
  add_executable(${name} main.cpp Options.cpp StdioPort.cpp PtyPort.cpp $<TARGET_OBJECTS:${name}_sketch>)
  target_link_libraries(${name} PRIVATE vr_host_arduino vr_sim vr_recording ${VRDUINO_LIBRARIES})
  vrduino_warnings(${name})
endfunction()

vrduino_add_virtual_board(vrduino-sim ${sim_wrapper})

# build/vrduino-sim-flat: the same virtual board with the sketch as a user sets it up for the
# handout's Serial Plotter check: streamMode FLAT at start-up and the on-board self-tests on (the
# two settings edited in a copy of vrduino.ino; everything else is the real sketch). Used by
# web/test/serialplotter-legend.test.js to feed the real plotter parser a whole FLAT session.
file(READ ${sim_sketch_ino_path} sim_flat_ino)
function(sim_flat_edit from to)
  string(FIND "${sim_flat_ino}" "${from}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "vrduino-sim-flat: '${from}' is not in ${sim_sketch_ino_path}; update tools/vrduino-sim/CMakeLists.txt")
  endif()
  string(REPLACE "${from}" "${to}" edited "${sim_flat_ino}")
  set(sim_flat_ino "${edited}" PARENT_SCOPE)
endfunction()
sim_flat_edit("streamMode = protocol::StreamMode::Info" "streamMode = protocol::StreamMode::Flat")
sim_flat_edit("const bool test = false" "const bool test = true")
set(sim_flat_ino_path ${CMAKE_CURRENT_BINARY_DIR}/flat/${sim_sketch_name}.ino)
file(WRITE ${sim_flat_ino_path}.in "${sim_flat_ino}")
configure_file(${sim_flat_ino_path}.in ${sim_flat_ino_path} COPYONLY)
set(sim_flat_wrapper ${CMAKE_CURRENT_BINARY_DIR}/flat/${sim_sketch_name}.ino.cpp)
file(WRITE ${sim_flat_wrapper}.in "// Generated: the FLAT-start copy of the sketch compiled as C++.\n#include <Arduino.h>\n#line 1 \"${sim_flat_ino_path}\"\n#include \"${sim_flat_ino_path}\"\n")
configure_file(${sim_flat_wrapper}.in ${sim_flat_wrapper} COPYONLY)
set_source_files_properties(${sim_flat_wrapper} PROPERTIES OBJECT_DEPENDS ${sim_flat_ino_path})
vrduino_add_virtual_board(vrduino-sim-flat ${sim_flat_wrapper})
# Its --help and messages name it and say how it differs (Options.cpp).
target_compile_definitions(vrduino-sim-flat PRIVATE VRDUINO_SIM_FLAT=1)

# ctest vrduino_sim_stream: the simulator end to end over stdio (--fast) and a pty; see the file.
add_executable(sim_stream_check test/sim_stream_check.cpp)
target_link_libraries(sim_stream_check PRIVATE vr_math)
vrduino_warnings(sim_stream_check)
set_target_properties(sim_stream_check PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_test(NAME vrduino_sim_stream
         COMMAND sim_stream_check $<TARGET_FILE:vrduino-sim> ${CMAKE_CURRENT_BINARY_DIR}
                 ${CMAKE_SOURCE_DIR}/test/data/recordings/turn_tilted.csv)
set_tests_properties(vrduino_sim_stream PROPERTIES TIMEOUT 240)

# The command line: --help documents every option; bad input gives a message and status 2.
add_test(NAME vrduino_sim_help COMMAND vrduino-sim --help)
set_tests_properties(vrduino_sim_help PROPERTIES PASS_REGULAR_EXPRESSION
  "--stdio.*--pty PATH.*--motion.*--replay FILE.csv.*--seed.*--imu.*--speed.*--fast.*--duration.*--start-us.*--eeprom FILE.*--quiet.*--help")
add_test(NAME vrduino_sim_bad_option COMMAND vrduino-sim --speed fast)
set_tests_properties(vrduino_sim_bad_option PROPERTIES WILL_FAIL TRUE)
add_test(NAME vrduino_sim_bad_option_message COMMAND vrduino-sim --speed fast)
set_tests_properties(vrduino_sim_bad_option_message PROPERTIES PASS_REGULAR_EXPRESSION "--speed needs a number")
# The column names and command keys the help gives are the ones the reader and the sketch use.
add_test(NAME vrduino_sim_help_names COMMAND vrduino-sim --help)
set_tests_properties(vrduino_sim_help_names PROPERTIES PASS_REGULAR_EXPRESSION
  "command bytes[ \n]+0-7, r, b, m, \\?.*--replay FILE\\.csv  replay a recording instead \\(CSV: t_s,gyr_")
add_test(NAME vrduino_sim_help_names_no_timeS COMMAND vrduino-sim --help)
set_tests_properties(vrduino_sim_help_names_no_timeS PROPERTIES FAIL_REGULAR_EXPRESSION "timeS")
# --duration 0 would run until killed: rejected with a message and status 2.
vrduino_tool_test(vrduino_sim_duration_zero vrduino-sim 2 "-DARGS=--fast|--duration|0" "-DSTDERR_REGEX=--duration needs simulated seconds > 0")
set_tests_properties(vrduino_sim_duration_zero PROPERTIES TIMEOUT 20)
# vrduino-sim-flat's help names it and says what differs: FLAT at start-up and the self-tests.
vrduino_tool_test(vrduino_sim_flat_help vrduino-sim-flat 0 "-DARGS=--help"
                  "-DSTDOUT_REGEX=^Usage: vrduino-sim-flat \\[options\\].*starts in FLAT.*test = true.*--duration S")
add_test(NAME vrduino_sim_help_not_flat COMMAND vrduino-sim --help)
set_tests_properties(vrduino_sim_help_not_flat PROPERTIES FAIL_REGULAR_EXPRESSION "vrduino-sim-flat|starts in FLAT")
vrduino_tool_test(vrduino_sim_flat_bad_option vrduino-sim-flat 2 "-DARGS=--bogus" "-DSTDERR_REGEX=^vrduino-sim-flat: unknown option '--bogus'")
# Options that would be ignored together are refused with a message (exit 2).
foreach(case "fast_speed|--fast|--speed|3|--fast and --speed exclude each other"
             "motion_replay|--motion|full|--replay|x.csv|--motion and --replay exclude each other"
             "magnet_replay|--replay|x.csv|--magnet|5|--magnet, --steel-desk and --mag-ideal shape the synthetic")
  string(REPLACE "|" ";" parts "${case}")
  list(POP_FRONT parts name)
  list(POP_BACK parts message)
  string(REPLACE ";" "|" args "${parts}")
  vrduino_tool_test(vrduino_sim_conflict_${name} vrduino-sim 2 "-DARGS=${args}" "-DSTDERR_REGEX=${message}")
endforeach()
vrduino_tool_test(vrduino_sim_missing_replay vrduino-sim 1 "-DARGS=--replay|${CMAKE_CURRENT_BINARY_DIR}/no-such-file.csv"
                  "-DSTDERR_REGEX=no-such-file.csv: cannot open the file")
