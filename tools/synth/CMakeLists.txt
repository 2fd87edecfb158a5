# vrduino-synth: synthetic head-motion recordings with truth, and the sketch's built-in recording.
add_executable(vrduino-synth main.cpp)
target_link_libraries(vrduino-synth PRIVATE vr_sim vr_recording)
vrduino_warnings(vrduino-synth)

# Command-line tests (tools/replay/RunTool.cmake): help, a bad option, and a recording that
# vrduino-eval reads and scores (z-up truth, scored column, the rate in the first comment).
set(synth_out ${CMAKE_CURRENT_BINARY_DIR}/synth_test.csv)
vrduino_tool_test(synth_help vrduino-synth 0 "-DARGS=--help" "-DSTDOUT_REGEX=usage: vrduino-synth.*--out FILE\\.csv.*--seed N")
vrduino_tool_test(synth_bad_option vrduino-synth 2 "-DARGS=--out|${synth_out}.unused|--rate|fast"
                  "-DSTDERR_REGEX=--rate must be a number of Hz")
vrduino_tool_test(synth_unknown_option vrduino-synth 2 "-DARGS=--bogus" "-DSTDERR_REGEX=unknown argument '--bogus'")
# The help names the time column as the reader wants it and as synth writes it (t_s).
vrduino_tool_test(synth_help_time_column vrduino-synth 0 "-DARGS=--help" "-DSTDOUT_REGEX=--out FILE\\.csv     write a recording with truth \\(columns t_s, gyr_")
# --mag only applies to --out: with --header alone it is refused, not silently ignored.
vrduino_tool_test(synth_header_mag vrduino-synth 2 "-DARGS=--header|${synth_out}.unused.h|--mag"
                  "-DSTDERR_REGEX=--mag adds columns to the --out recording")
# Sizes it cannot make: more than an hour at 1 kHz (it is made in memory; a day crashed with
# bad_alloc), fewer than two samples (it wrote an empty recording and said so with exit 0), and a
# negative size of a stress.
vrduino_tool_test(synth_too_long vrduino-synth 2 "-DARGS=--out|${synth_out}.unused|--duration|86400"
                  "-DSTDERR_REGEX=--out: 86400 s at 1000 Hz is 86400000 samples, more than the 3600000")
vrduino_tool_test(synth_too_short vrduino-synth 2 "-DARGS=--out|${synth_out}.unused|--rate|0.5|--duration|1"
                  "-DSTDERR_REGEX=--out: 1 s at 0.5 Hz is 0 samples; a recording needs at least 2")
# A built-in recording too large for the sketch's flash is refused before the --out recording is
# written (it used to be written first).
vrduino_tool_test(synth_header_too_large vrduino-synth 1 "-DARGS=--out|${synth_out}.not-written|--header|${synth_out}.h|--duration|100"
                  "-DSTDERR_REGEX=the built-in recording must fit in 40960 bytes" "-DFILE_ABSENT=${synth_out}.not-written")
vrduino_tool_test(synth_negative_stress vrduino-synth 2 "-DARGS=--out|${synth_out}.unused|--vibration-mps2|-5"
                  "-DSTDERR_REGEX=--vibration-mps2 is a size: it must be >= 0")
vrduino_tool_test(synth_write vrduino-synth 0 "-DARGS=--out|${synth_out}|--duration|12|--rate|200"
                  "-DSTDOUT_REGEX=wrote 2400 samples \\(12\\.000 s at 200 Hz\\)"
                  -DFILE_CHECK=${synth_out}
                  "-DFILE_REGEX=^# source: vrduino-synth [^\n]*; sample rate 200 Hz;[^\n]*z-up[^\n]*\nt_s,gyr_x_dps,gyr_y_dps,gyr_z_dps,acc_x_mps2,acc_y_mps2,acc_z_mps2,truth_w,truth_x,truth_y,truth_z,scored\n0,")
set_tests_properties(synth_write PROPERTIES FIXTURES_SETUP synth_recording)
vrduino_tool_test(synth_eval_scores vrduino-eval 0 "-DARGS=--filter|comp:alpha=0.9995|--json|${synth_out}"
                  -DJSON_CHECK=ON)
set_tests_properties(synth_eval_scores PROPERTIES FIXTURES_REQUIRED synth_recording)
# With a perfect sensor, integrating the gyro from the first sample follows the written truth:
# checks the truth's world (z-up), its time base and the sample rate together.
set(synth_ideal ${CMAKE_CURRENT_BINARY_DIR}/synth_test_ideal.csv)
vrduino_tool_test(synth_write_ideal vrduino-synth 0 "-DARGS=--out|${synth_ideal}|--duration|12|--rate|200|--ideal"
                  -DFILE_CHECK=${synth_ideal} "-DFILE_REGEX=\\(ideal sensor\\)")
set_tests_properties(synth_write_ideal PROPERTIES FIXTURES_SETUP synth_recording_ideal)
vrduino_tool_test(synth_eval_ideal_follows_truth vrduino-eval 0 "-DARGS=--filter|gyro|--json|${synth_ideal}"
                  -DJSON_CHECK=ON -DJSON_GYRO_INCLINATION_BELOW=0.5)
set_tests_properties(synth_eval_ideal_follows_truth PROPERTIES FIXTURES_REQUIRED synth_recording_ideal)
# --mag: the raw field (the board's iron) and beside it the calibrated one, which recommended-9d
# reads: over a minute of head motion it holds the heading to below 1° RMS (the 6D tracker: 1.35°).
set(synth_mag ${CMAKE_CURRENT_BINARY_DIR}/synth_test_mag.csv)
vrduino_tool_test(synth_write_mag vrduino-synth 0 "-DARGS=--out|${synth_mag}|--duration|60|--rate|200|--mag"
                  -DFILE_CHECK=${synth_mag}
                  "-DFILE_REGEX=\nt_s,gyr_x_dps,gyr_y_dps,gyr_z_dps,acc_x_mps2,acc_y_mps2,acc_z_mps2,mag_x_uT,mag_y_uT,mag_z_uT,magcal_x_uT,magcal_y_uT,magcal_z_uT,truth_w")
set_tests_properties(synth_write_mag PROPERTIES FIXTURES_SETUP synth_recording_mag)
vrduino_tool_test(synth_eval_9d_holds_heading vrduino-eval 0 "-DARGS=--quiet|--filter|recommended-9d|${synth_mag}"
                  "-DSTDOUT_REGEX=\nrecommended-9d +[0-9.]+ +[0-9.]+ +0\\.[0-9]+ ")
set_tests_properties(synth_eval_9d_holds_heading PROPERTIES FIXTURES_REQUIRED synth_recording_mag)
