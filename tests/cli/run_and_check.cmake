# Runs the phong-editor command line and checks its exit code (and optionally its stderr and that
# an output folder stayed empty): the exit codes and flags are a contract for scripts.
#   cmake -DCOMMAND="a|b|c" -DEXPECT_CODE=2 [-DEXPECT_STDERR=regex] [-DEXPECT_STDOUT=regex]
#         [-DEMPTY_DIR=path] [-DMAKE_DIR=path] -P run_and_check.cmake
# EMPTY_DIR is removed first and must hold nothing after; MAKE_DIR is made, empty, first (for a
# command that writes a file there).
string(REPLACE "|" ";" command "${COMMAND}")
if(DEFINED EMPTY_DIR)
  file(REMOVE_RECURSE "${EMPTY_DIR}")
endif()
if(DEFINED MAKE_DIR)
  file(REMOVE_RECURSE "${MAKE_DIR}")
  file(MAKE_DIRECTORY "${MAKE_DIR}")
endif()
execute_process(COMMAND ${command} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code STREQUAL EXPECT_CODE)
  message(FATAL_ERROR "exit code ${code}, expected ${EXPECT_CODE}\nstdout: ${out}\nstderr: ${err}")
endif()
if(DEFINED EXPECT_STDERR AND NOT err MATCHES "${EXPECT_STDERR}")
  message(FATAL_ERROR "stderr does not match '${EXPECT_STDERR}':\n${err}")
endif()
if(DEFINED EXPECT_STDOUT AND NOT out MATCHES "${EXPECT_STDOUT}")
  message(FATAL_ERROR "stdout does not match '${EXPECT_STDOUT}':\n${out}")
endif()
if(DEFINED EMPTY_DIR)
  file(GLOB written "${EMPTY_DIR}/*")
  if(written)
    message(FATAL_ERROR "expected nothing written, found: ${written}")
  endif()
endif()
message(STATUS "exit code ${code} as expected")
