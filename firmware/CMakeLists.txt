# `cmake --build build --target firmware`: cross-compiles the sketch for the Teensy 3.2 and 4.0 with
# arm-none-eabi-g++ against the project's link stand-in for the Teensyduino core, prints flash/RAM use
# and fails when the Teensy 3.2 image calls double-precision routines from the project's code.
#
# The cross-build is a separate CMake project (firmware/cross/, toolchain
# firmware/toolchain-arm-none-eabi.cmake) run as an ExternalProject in <build>/firmware/cross, so the host
# build neither needs nor looks for the ARM toolchain unless this target is built.
include(ExternalProject)

ExternalProject_Add(firmware
  SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/cross
  BINARY_DIR ${CMAKE_CURRENT_BINARY_DIR}/cross
  CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${CMAKE_CURRENT_SOURCE_DIR}/toolchain-arm-none-eabi.cmake
             -DCMAKE_BUILD_TYPE=
  BUILD_COMMAND ${CMAKE_COMMAND} --build <BINARY_DIR>
  INSTALL_COMMAND ""
  BUILD_ALWAYS TRUE
  EXCLUDE_FROM_ALL TRUE
  USES_TERMINAL_CONFIGURE TRUE
  USES_TERMINAL_BUILD TRUE)
