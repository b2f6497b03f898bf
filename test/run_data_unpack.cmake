# SPDX-License-Identifier: LGPL-3.0-or-later
# Unpacks the benchmark poses with scripts/unpack_data.sh into a fresh DEST, twice (the
# second run finds the files in place), and checks that the script verified the checksums
# and that lion-poses/05.obj has its 5000 vertices and horse-gallop/ its 24 frames.
#   -DSCRIPT=.../scripts/unpack_data.sh -DDEST=...
file(REMOVE_RECURSE ${DEST})
foreach(run first second)
  execute_process(COMMAND ${SCRIPT} ${DEST} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0 OR NOT out MATCHES "checksums verified")
    message(FATAL_ERROR "${run} run of unpack_data.sh failed (${status}):\n${out}${err}")
  endif()
endforeach()

file(STRINGS ${DEST}/lion-poses/05.obj vertices REGEX "^v ")
list(LENGTH vertices count)
if(NOT count EQUAL 5000)
  message(FATAL_ERROR "lion-poses/05.obj has ${count} vertices, not 5000")
endif()
file(GLOB frames ${DEST}/horse-gallop/*.obj)
list(LENGTH frames count)
if(NOT count EQUAL 24)
  message(FATAL_ERROR "horse-gallop/ has ${count} frames, not 24")
endif()
message(STATUS "${out}")
