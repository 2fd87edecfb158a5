# A command-line test of a tool: TOOL run with -DARGS=a|b|..., its exit status and output checked
# (tools/replay/RunTool.cmake; the options it takes are listed there).
function(vrduino_tool_test name tool rc)
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:${tool}> -DEXPECT_RC=${rc} ${ARGN}
                                -P ${CMAKE_SOURCE_DIR}/tools/replay/RunTool.cmake)
endfunction()

# Each subfolder with a CMakeLists.txt is one part (a host library or a command-line tool).
file(GLOB parts LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(part ${parts})
  if(IS_DIRECTORY ${part} AND EXISTS ${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
