# vr_filters: the registry of filters the replay and evaluation tools run (host only).
add_library(vr_filters STATIC FilterRegistry.cpp GyroFilter.cpp ComplementaryFilter.cpp)
target_include_directories(vr_filters PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vr_filters PUBLIC vr_recording Quaternion OrientationMath OrientationTracker)
if(TARGET HeadTracker)
  target_sources(vr_filters PRIVATE RecommendedFilter.cpp)
  target_compile_definitions(vr_filters PRIVATE VRDUINO_HAVE_HEAD_TRACKER)
  target_link_libraries(vr_filters PUBLIC HeadTracker)
endif()
vrduino_warnings(vr_filters)
set_property(GLOBAL APPEND PROPERTY VRDUINO_HOST_LIBRARIES vr_filters)

# The Madgwick reference (bench/reference, target BenchReference) is defined after host/, so it is
# looked for once the whole project is configured.
function(vrduino_filters_add_madgwick)
  if(TARGET BenchReference)
    target_sources(vr_filters PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/MadgwickFilter.cpp)
    target_compile_definitions(vr_filters PRIVATE VRDUINO_HAVE_MADGWICK)
    target_link_libraries(vr_filters PUBLIC BenchReference)
  endif()
endfunction()
if(CMAKE_VERSION VERSION_GREATER_EQUAL 3.19)
  cmake_language(DEFER DIRECTORY ${CMAKE_SOURCE_DIR} CALL vrduino_filters_add_madgwick)
endif()
