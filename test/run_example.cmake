# SPDX-License-Identifier: LGPL-3.0-or-later
# Smoke test of an example program: runs it, then checks that every expected output file
# exists and, for an OBJ or OFF mesh, has the expected number of vertices.
#   -DPROGRAM=path -DARGS="arg1|arg2|..." -DFILES="file1|file2|..." -DVERTICES=n [-DCLEAN=dir]
# CLEAN, if given, is removed before the run (so that no file is left from an earlier one).
if(CLEAN)
  file(REMOVE_RECURSE ${CLEAN})
endif()
string(REPLACE "|" ";" args "${ARGS}")
string(REPLACE "|" ";" files "${FILES}")
execute_process(COMMAND ${PROGRAM} ${args} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}")
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${PROGRAM} failed (${status}): ${err}")
endif()
foreach(f ${files})
  if(NOT EXISTS ${f})
    message(FATAL_ERROR "${f} was not written")
  endif()
  if(f MATCHES "\\.obj$")
    file(STRINGS ${f} lines REGEX "^v ")
    list(LENGTH lines n)
  elseif(f MATCHES "\\.off$")
    # The first line that is not the header, blank or a comment holds the counts.
    file(STRINGS ${f} lines REGEX "^[ \t]*[0-9]")
    list(GET lines 0 counts)
    string(REGEX MATCH "[0-9]+" n "${counts}")
  else()
    continue()
  endif()
  if(NOT n EQUAL VERTICES)
    message(FATAL_ERROR "${f} has ${n} vertices, expected ${VERTICES}")
  endif()
endforeach()
