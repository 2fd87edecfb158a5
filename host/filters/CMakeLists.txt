# vr_filters: the registry of filters the replay and evaluation tools run (host only).
add_library(vr_filters STATIC FilterRegistry.cpp GyroFilter.cpp ComplementaryFilter.cpp)
target_include_directories(vr_filters PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vr_filters PUBLIC vr_recording Quaternion OrientationMath OrientationTracker)
vrduino_warnings(vr_filters)
set_property(GLOBAL APPEND PROPERTY VRDUINO_HOST_LIBRARIES vr_filters)
