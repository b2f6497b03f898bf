# SPDX-License-Identifier: LGPL-3.0-or-later
# Builds TARGET of BUILD_DIR, a program that must not compile, and passes if the build fails
# and the compiler's first error line contains MESSAGE; with MAX_LINES and MAX_BYTES, the
# build's whole output must also be at most that long.
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --target ${TARGET}
                RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
if(status EQUAL 0)
  message(FATAL_ERROR "${TARGET} compiled, but it must not")
endif()
string(REGEX MATCH "[^\n]*error[^\n]*" first_error "${output}")
string(FIND "${first_error}" "${MESSAGE}" position)
if(position EQUAL -1)
  message(FATAL_ERROR "the first error line does not contain \"${MESSAGE}\":\n${first_error}\n\nfull output:\n${output}")
endif()
message(STATUS "first error: ${first_error}")
if(MAX_LINES)
  string(LENGTH "${output}" bytes)
  string(REGEX MATCHALL "\n" newlines "${output}")
  list(LENGTH newlines lines)
  message(STATUS "the build's output: ${lines} lines, ${bytes} bytes")
  if(lines GREATER MAX_LINES OR bytes GREATER MAX_BYTES)
    message(FATAL_ERROR "the build's output is longer than ${MAX_LINES} lines or ${MAX_BYTES} bytes:\n${output}")
  endif()
endif()
