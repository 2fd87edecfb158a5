# build/vrduino-replay: runs one filter over a recording, writes t_s,w,x,y,z to stdout.
add_executable(vrduino-replay main.cpp)
target_link_libraries(vrduino-replay PRIVATE vr_filters vr_recording)
vrduino_warnings(vrduino-replay)

# Command-line tests (no BROAD data needed: small hand-made files in test/data/recordings).
set(recordings ${CMAKE_SOURCE_DIR}/test/data/recordings)
vrduino_tool_test(replay_help vrduino-replay 0 "-DARGS=--help" "-DSTDOUT_REGEX=--alpha VALUE.*gyro")
vrduino_tool_test(replay_output vrduino-replay 0 "-DARGS=--filter|gyro|${recordings}/turn_tilted.csv"
                  "-DSTDOUT_REGEX=^t_s,w,x,y,z\n0\\.000000(,-?[01]\\.[0-9][0-9][0-9][0-9][0-9][0-9][0-9]).*\n0\\.010000,.*\n2\\.990000(,-?[01]\\.[0-9]+)(,-?[01]\\.[0-9]+)(,-?[01]\\.[0-9]+)(,-?[01]\\.[0-9]+)\n$"
                  -DSTDOUT_LINES=301)
vrduino_tool_test(replay_comp_alpha vrduino-replay 0 "-DARGS=--filter|comp|--alpha=0.99|${recordings}/turn_tilted.csv"
                  -DSTDOUT_LINES=301)
vrduino_tool_test(replay_9d_options vrduino-replay 0 "-DARGS=--filter|recommended-9d|--tau_mag_s|5|--mag_rate_hz|50|${recordings}/turn_tilted.csv"
                  -DSTDOUT_LINES=301)
vrduino_tool_test(replay_9d_bad_option vrduino-replay 2 "-DARGS=--filter|recommended-9d|--mag_dip_tolerance_deg|200|${recordings}/turn_tilted.csv"
                  "-DSTDERR_REGEX=--mag_dip_tolerance_deg")
vrduino_tool_test(replay_9d_raw_field_note vrduino-replay 0 "-DARGS=--filter|recommended-9d|${recordings}/vrduino_raw_mag_only.csv"
                  "-DSTDERR_REGEX=vrduino_raw_mag_only\\.csv: recommended-9d: a VRduino recording without magcal_\\*_uT columns.*ran as the 6D one"
                  -DSTDOUT_LINES=101)
vrduino_tool_test(eval_9d_raw_field_note vrduino-eval 0 "-DARGS=--quiet|--filter|recommended-9d|${recordings}/vrduino_raw_mag_only.csv"
                  "-DSTDERR_REGEX=vrduino-eval: note: vrduino_raw_mag_only, recommended-9d: a VRduino recording without magcal")
vrduino_tool_test(replay_default_filter vrduino-replay 0 "-DARGS=${recordings}/turn_tilted.csv" -DSTDOUT_LINES=301)
vrduino_tool_test(replay_missing_file vrduino-replay 1 "-DARGS=${recordings}/no_such_file.csv"
                  "-DSTDERR_REGEX=no_such_file\\.csv: cannot open")
vrduino_tool_test(replay_non_numeric vrduino-replay 1 "-DARGS=${recordings}/bad_non_numeric.csv"
                  "-DSTDERR_REGEX=bad_non_numeric\\.csv:4:8: non-numeric value 'abc' in column gyr_y_dps")
vrduino_tool_test(replay_time_backwards vrduino-replay 1 "-DARGS=${recordings}/bad_time_backwards.csv"
                  "-DSTDERR_REGEX=bad_time_backwards\\.csv:5:1: time goes backwards")
vrduino_tool_test(replay_missing_column vrduino-replay 1 "-DARGS=${recordings}/bad_missing_column.csv"
                  "-DSTDERR_REGEX=bad_missing_column\\.csv:2:1: missing required column acc_z_mps2")
vrduino_tool_test(replay_unknown_filter vrduino-replay 2 "-DARGS=--filter|nope|${recordings}/turn_tilted.csv"
                  "-DSTDERR_REGEX=unknown filter 'nope'")
vrduino_tool_test(replay_bad_value vrduino-replay 2 "-DARGS=--filter|comp|--alpha|abc|${recordings}/turn_tilted.csv"
                  "-DSTDERR_REGEX=--alpha: 'abc' is not a finite number")
vrduino_tool_test(replay_out_of_range vrduino-replay 2 "-DARGS=--filter|comp|--alpha|1.5|${recordings}/turn_tilted.csv"
                  "-DSTDERR_REGEX=outside the range")
vrduino_tool_test(replay_option_of_other_filter vrduino-replay 2 "-DARGS=--filter|gyro|--alpha|0.5|${recordings}/turn_tilted.csv"
                  "-DSTDERR_REGEX=not a setting of filter gyro")
vrduino_tool_test(replay_no_input vrduino-replay 2 "-DARGS=--filter|gyro" "-DSTDERR_REGEX=no recording given")
vrduino_tool_test(replay_recording_as_filter vrduino-replay 2 "-DARGS=--filter|${recordings}/turn_tilted.csv"
                  "-DSTDERR_REGEX=unknown filter '[^']*turn_tilted\\.csv'")
vrduino_tool_test(replay_fractional_samples vrduino-replay 2 "-DARGS=--filter|recommended|--calibration_samples|1.5|${recordings}/turn_tilted.csv"
                  "-DSTDERR_REGEX=--calibration_samples 1.5 is not a whole number of samples")
vrduino_tool_test(replay_range_message vrduino-replay 2 "-DARGS=--filter|comp|--alpha|-1|${recordings}/turn_tilted.csv"
                  "-DSTDERR_REGEX=--alpha -1 is outside the range of filter comp: 0 to 1\n")
vrduino_tool_test(replay_missing_value vrduino-replay 2 "-DARGS=${recordings}/turn_tilted.csv|--alpha" "-DSTDERR_REGEX=needs a value")

# Broken recordings (NUL byte, 10 MB line, 2 GB sparse file, 1e39, zero truth; a BOM is read):
# status 1 with FILE:LINE:COLUMN, within 256 MB of address space (not under the sanitizers,
# which reserve far more). The script says how long each run took.
if(VRDUINO_SANITIZE)
  set(bad_recordings_memory --no-memory-limit)
else()
  set(bad_recordings_memory "")
endif()
add_test(NAME replay_eval_bad_recordings
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test/bad_recordings.sh $<TARGET_FILE:vrduino-replay>
                 $<TARGET_FILE:vrduino-eval> ${CMAKE_CURRENT_BINARY_DIR} ${bad_recordings_memory})
set_tests_properties(replay_eval_bad_recordings PROPERTIES TIMEOUT 120)
