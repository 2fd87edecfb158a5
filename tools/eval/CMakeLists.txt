# build/vrduino-eval: scores filters on recordings with truth (BROAD metric), table / JSON / HTML.
find_package(Threads REQUIRED)
add_executable(vrduino-eval main.cpp Evaluation.cpp TextReport.cpp JsonReport.cpp HtmlReport.cpp)
target_link_libraries(vrduino-eval PRIVATE vr_filters vr_metric vr_recording Threads::Threads)
vrduino_warnings(vrduino-eval)
