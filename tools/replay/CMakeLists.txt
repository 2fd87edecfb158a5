# build/vrduino-replay: runs one filter over a recording, writes t_s,w,x,y,z to stdout.
add_executable(vrduino-replay main.cpp)
target_link_libraries(vrduino-replay PRIVATE vr_filters vr_recording)
vrduino_warnings(vrduino-replay)
