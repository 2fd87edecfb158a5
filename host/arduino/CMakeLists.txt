# vr_host_arduino: the host implementation of the project's Arduino/Teensy API (firmware/arduino-api)
# for the virtual board and the tests: simulated clock, Serial buffers, Wire onto register-level
# devices, EEPROM in a file. See HostArduino.h.
add_library(vr_host_arduino STATIC
  HostTime.cpp HostSerial.cpp HostWire.cpp HostEeprom.cpp
  ${CMAKE_SOURCE_DIR}/firmware/arduino-api/common/Print.cpp)
target_include_directories(vr_host_arduino PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/firmware/arduino-api)
# VrduinoClock.h (OrientationTracker) and VrduinoI2cBus.h (Mpu9250) are the interfaces the board shares with the devices.
target_link_libraries(vr_host_arduino PUBLIC OrientationTracker)
target_include_directories(vr_host_arduino PUBLIC ${CMAKE_SOURCE_DIR}/lib/Mpu9250/src)
vrduino_warnings(vr_host_arduino)
set_property(GLOBAL APPEND PROPERTY VRDUINO_HOST_LIBRARIES vr_host_arduino)
