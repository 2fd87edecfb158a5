# build/vrduino-eval: scores filters on recordings with truth (BROAD metric), table / JSON / HTML.
find_package(Threads REQUIRED)
# vr_eval: the evaluation, resampling and cross-validation (also linked by test/test_cross_validation).
add_library(vr_eval STATIC Evaluation.cpp Resample.cpp CrossValidation.cpp CrossValidationReport.cpp ParallelFor.cpp)
target_include_directories(vr_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vr_eval PUBLIC vr_filters vr_metric vr_recording Threads::Threads)
vrduino_warnings(vr_eval)
add_executable(vrduino-eval main.cpp TextReport.cpp JsonReport.cpp HtmlReport.cpp)
target_link_libraries(vrduino-eval PRIVATE vr_eval)
vrduino_warnings(vrduino-eval)

set(recordings ${CMAKE_SOURCE_DIR}/test/data/recordings)
function(vrduino_eval_test name rc)
  vrduino_tool_test(${name} vrduino-eval ${rc} ${ARGN})
endfunction()
vrduino_eval_test(eval_help 0 "-DARGS=--help" "-DSTDOUT_REGEX=--plot FILE.html.*--alpha VALUE")
# The exact recording: gyro integration from a level start scores ~0 inclination.
vrduino_eval_test(eval_json 0 "-DARGS=--json|--quiet|--filter|gyro,comp:alpha=0.99|--filter|comp|${recordings}/turn_tilted.csv"
                  -DJSON_CHECK=ON -DJSON_GYRO_INCLINATION_BELOW=0.01)
vrduino_eval_test(eval_table 0 "-DARGS=--filter|gyro|${recordings}/turn_tilted.csv"
                  "-DSTDOUT_REGEX=filter gyro\ntrial .*turn_tilted .*mean of 1 trials"
                  "-DSTDERR_REGEX=\\[trial 1/1\\] turn_tilted: gyro")
vrduino_eval_test(eval_folder_with_bad_file 1 "-DARGS=--quiet|--filter|gyro|${recordings}"
                  "-DSTDERR_REGEX=bad_[a-z_]+\\.csv:[0-9]+:[0-9]+: ")
vrduino_eval_test(eval_unknown_option 2 "-DARGS=--frobnicate|${recordings}/turn_tilted.csv" "-DSTDERR_REGEX=unknown option --frobnicate")
vrduino_eval_test(eval_bad_spec 2 "-DARGS=--filter|comp:beta=1|${recordings}/turn_tilted.csv" "-DSTDERR_REGEX=has no option 'beta'")
vrduino_eval_test(eval_no_truth 1 "-DARGS=--quiet|${recordings}/bad_missing_column.csv" "-DSTDERR_REGEX=missing required column")
# A trial with nothing to score is an error naming it, not a table of '-' left out of the means.
vrduino_eval_test(eval_nothing_scored 1 "-DARGS=--quiet|${recordings}/turn_tilted.csv|${recordings}/bad_nothing_scored.csv"
                  "-DSTDERR_REGEX=bad_nothing_scored\\.csv: no sample is scored")
vrduino_eval_test(eval_plot 0 "-DARGS=--quiet|--filter|gyro,comp|--plot|${CMAKE_CURRENT_BINARY_DIR}/eval_plot_test.html|${recordings}/turn_tilted.csv"
                  "-DSTDOUT_REGEX=summary" "-DFILE_CHECK=${CMAKE_CURRENT_BINARY_DIR}/eval_plot_test.html"
                  "-DFILE_REGEX=<h2>turn_tilted</h2>.*<svg .*inclination error.*<polyline .*stroke=.#d62728.*<polyline .*stroke=.#1f77b4.*angular rate.*</svg>.*</html>"
                  "-DFILE_NOT_REGEX=<script|<link|<img|src=")
vrduino_eval_test(eval_plot_unwritable 1 "-DARGS=--quiet|--filter|gyro|--plot|/nonexistent-dir/x.html|${recordings}/turn_tilted.csv"
                  "-DSTDERR_REGEX=cannot write the HTML report")
# --cross-validate and --resample on the command line (the selection itself: test/test_cross_validation.cpp).
vrduino_eval_test(eval_cv_help 0 "-DARGS=--help" "-DSTDOUT_REGEX=--resample HZ.*--cross-validate .*--grid OPT=V")
vrduino_eval_test(eval_help_9d_grid 0 "-DARGS=--help" "-DSTDOUT_REGEX=grid of recommended-9d [^\n]*\n  tau_mag_s \\{5,10,20\\}[^\n]*objective: mean inclination \\+ mean total \\+ 1 min x mean .drift.\n.*  recommended-9d\n")
vrduino_eval_test(eval_cv_too_few_trials 2 "-DARGS=--cross-validate|${recordings}/turn_tilted.csv" "-DSTDERR_REGEX=needs at least 3 trials")
vrduino_eval_test(eval_cv_bad_grid 2 "-DARGS=--cross-validate|--grid|tau_acc_s=1,x|${recordings}/turn_tilted.csv" "-DSTDERR_REGEX=--tau_acc_s: 'x' is not a")
vrduino_eval_test(eval_cv_grid_unknown_option 2 "-DARGS=--cross-validate|--grid|alpha=1,2|${recordings}/turn_tilted.csv" "-DSTDERR_REGEX=has no option 'alpha'")
vrduino_eval_test(eval_grid_without_cv 2 "-DARGS=--grid|tau_acc_s=1,2|${recordings}/turn_tilted.csv" "-DSTDERR_REGEX=--grid needs --cross-validate")
vrduino_eval_test(eval_cv_json 2 "-DARGS=--cross-validate|--json|${recordings}/turn_tilted.csv" "-DSTDERR_REGEX=text report only")
vrduino_eval_test(eval_resample_bad 2 "-DARGS=--resample|fast|${recordings}/turn_tilted.csv" "-DSTDERR_REGEX=--resample: expected a rate in Hz")
vrduino_eval_test(eval_resample_not_a_fraction 1 "-DARGS=--quiet|--filter|gyro|--resample|77|${recordings}/turn_tilted.csv" "-DSTDERR_REGEX=cannot resample from .* a lower rate must be")
