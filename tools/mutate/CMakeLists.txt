# scripts/mutate, the mutation-testing tool (Node.js, standard library only; docs/mutation-testing.md).
# Nothing to build; its tests (tools/mutate/test/*.test.js, node:test) run the real tool on copies
# of tools/mutate/test/fixture in a temporary folder, the C++ fixture built with this build's C++
# compiler. One ctest per file (mutate_tool_cli, mutate_tool_run_js, ...), so that ctest -j runs
# them side by side; ctest -R mutate_tool runs them all. scripts/install-deps.sh installs Node.js
# with every part; without it these tests are left out, with a warning.
find_program(VRDUINO_NODE node)
if(NOT VRDUINO_NODE)
  # The libraries, the firmware and the host tools do not need Node.js; only these tests do.
  message(WARNING "node (Node.js) not found: the mutate_tool tests are left out "
                  "(scripts/install-deps.sh host installs it; the web bridge needs it too)")
  return()
endif()
file(GLOB mutate_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*.test.js)
foreach(file ${mutate_tests})
  get_filename_component(name ${file} NAME_WE)
  string(REPLACE "-" "_" name ${name})
  add_test(NAME mutate_tool_${name} COMMAND ${VRDUINO_NODE} --test ${file})
  set_tests_properties(mutate_tool_${name} PROPERTIES TIMEOUT 300 ENVIRONMENT "MUTATE_TEST_CXX=${CMAKE_CXX_COMPILER}")
endforeach()
