# bench-host: Google Benchmark timings of the same operations on the host, plus replay throughput.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  add_custom_target(bench-host
    COMMAND ${CMAKE_COMMAND} -E echo "bench-host: Google Benchmark (Debian libbenchmark-dev) not found; run scripts/install-deps.sh"
    COMMAND ${CMAKE_COMMAND} -E false)
  return()
endif()
add_executable(bench-host bench_host.cpp ../common/BenchOperations.cpp ../common/BenchSamples.cpp)
target_include_directories(bench-host PRIVATE ../common)
target_compile_definitions(bench-host PRIVATE ${VRDUINO_BENCH_DEFINITIONS})
target_link_libraries(bench-host PRIVATE ${VRDUINO_LIBRARIES} BenchReference vr_recording benchmark::benchmark)
vrduino_warnings(bench-host)
