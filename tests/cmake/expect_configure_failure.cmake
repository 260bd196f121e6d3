# cmake -DSOURCE_DIR=<src> -DBINARY_DIR=<scratch> -DEXPECT=<regex> [-DGENERATOR=<g>]
#       [-DARGS=<a|b|...>] -P expect_configure_failure.cmake
# Configures SOURCE_DIR in an emptied BINARY_DIR; passes only if the configure FAILS
# and its output, with runs of white space made single blanks (CMake wraps long
# messages), matches the regex EXPECT.
# ARGS separates configure arguments with '|' (a ';' would split the add_test command).
cmake_minimum_required(VERSION 3.20)
string(REPLACE "|" ";" args "${ARGS}")
file(REMOVE_RECURSE "${BINARY_DIR}")
set(generator_args)
if(GENERATOR)
  set(generator_args -G "${GENERATOR}")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${BINARY_DIR}" ${generator_args} ${args}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(rc EQUAL 0)
  message(FATAL_ERROR "configure of ${SOURCE_DIR} succeeded; it had to fail. Output:\n${out}")
endif()
string(REGEX REPLACE "[ \t\r\n]+" " " flat "${out}")
if(NOT flat MATCHES "${EXPECT}")
  message(FATAL_ERROR "configure failed, but its output lacks \"${EXPECT}\". Output:\n${out}")
endif()
message(STATUS "configure failed as expected with \"${EXPECT}\"")
