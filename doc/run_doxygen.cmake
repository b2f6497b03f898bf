# SPDX-License-Identifier: LGPL-3.0-or-later
# Runs Doxygen and fails on any warning: on a non-zero exit status (the Doxyfile sets
# WARN_AS_ERROR = FAIL_ON_WARNINGS), on a non-empty warning log, or on a warning printed
# on the standard error (for instance about the configuration itself).
#   cmake -DDOXYGEN_EXECUTABLE=doxygen -DDOXYFILE=BUILD/doc/Doxyfile \
#         -DWARN_LOGFILE=BUILD/doc/doxygen_warnings.log -P doc/run_doxygen.cmake
foreach(variable DOXYGEN_EXECUTABLE DOXYFILE WARN_LOGFILE)
  if(NOT DEFINED ${variable})
    message(FATAL_ERROR "run_doxygen.cmake: define ${variable}")
  endif()
endforeach()

file(REMOVE "${WARN_LOGFILE}")
execute_process(COMMAND "${DOXYGEN_EXECUTABLE}" "${DOXYFILE}"
                RESULT_VARIABLE status
                ERROR_VARIABLE errors)

set(log "")
if(EXISTS "${WARN_LOGFILE}")
  file(READ "${WARN_LOGFILE}" log)
endif()
string(STRIP "${log}" log)
string(STRIP "${errors}" errors)
if(NOT errors STREQUAL "")
  message("${errors}")
endif()
if(NOT log STREQUAL "")
  message("${log}")
  string(REGEX MATCHALL "\n" lines "${log}\n")
  list(LENGTH lines count)
  message(FATAL_ERROR "Doxygen: ${count} line(s) of warnings (${WARN_LOGFILE})")
endif()
if(NOT status EQUAL 0)
  message(FATAL_ERROR "Doxygen failed (exit status ${status})")
endif()
if(errors MATCHES "[Ww]arning|[Ee]rror")
  message(FATAL_ERROR "Doxygen printed warnings or errors on the standard error")
endif()
