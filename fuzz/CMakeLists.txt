# Fuzz targets for libFuzzer (clang only; the main build uses g++): see scripts/fuzz.sh, which
# configures this folder as its own project in build-fuzz/ with clang++ and runs every target on
# its seed corpus in fuzz/corpus/<target>/.
#   fuzz_protocol     the sketch's command bytes (VrduinoApp, lib/SerialProtocol)
#   fuzz_recording    the recording CSV reader (host/recording)
#   fuzz_calibration  the EEPROM calibration record (lib/Calibration)
#   fuzz_trackers     OrientationTracker and HeadTracker (6D, 9D) updates and the magnetometer fit check on extreme floats
cmake_minimum_required(VERSION 3.20)  # as the top-level CMakeLists.txt
project(vrduino_fuzz LANGUAGES CXX)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz targets need clang++ with libFuzzer: cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++")
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
get_filename_component(root ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)

# Every Arduino library of lib/ and the recording reader, instrumented for coverage and built with
# AddressSanitizer and UndefinedBehaviorSanitizer (any report aborts: -fno-sanitize-recover).
set(fuzz_flags -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
file(GLOB lib_src_dirs LIST_DIRECTORIES true ${root}/lib/*/src)
file(GLOB_RECURSE lib_sources CONFIGURE_DEPENDS ${root}/lib/*/src/*.cpp)
add_library(vr_fuzz_code STATIC ${lib_sources} ${root}/host/recording/RecordingReader.cpp
            ${root}/host/recording/RecordingWriter.cpp)
target_include_directories(vr_fuzz_code PUBLIC ${lib_src_dirs} ${root}/host/recording ${root}/host/sim ${root}/test
                           ${root}/test/support ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(vr_fuzz_code PUBLIC ${fuzz_flags} -Wall -Wextra -Werror PRIVATE -fsanitize=fuzzer-no-link)

foreach(target fuzz_protocol fuzz_recording fuzz_calibration fuzz_trackers)
  add_executable(${target} ${target}.cpp)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${target} PRIVATE vr_fuzz_code)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer ${fuzz_flags})
endforeach()
