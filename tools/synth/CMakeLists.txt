# vrduino-synth: synthetic head-motion recordings with truth, and the sketch's built-in recording.
add_executable(vrduino-synth main.cpp)
target_link_libraries(vrduino-synth PRIVATE vr_sim)
vrduino_warnings(vrduino-synth)
