# SPDX-License-Identifier: LGPL-3.0-or-later
# Out of memory ends in an error that names it, never a hang or a crash: the demo (its
# refinement factorizes with the supernodal LL^T) under address-space limits from too
# little to enough, each run given at most 60 s. A run either succeeds or exits with status
# 1 and "std::bad_alloc" in its message; a limit too small for the program to load at all
# (status 127 from the loader) is skipped.
#   -DCLI=path -DOUT=folder
file(REMOVE_RECURSE ${OUT})
set(failures 0)
set(successes 0)
foreach(limit_kib RANGE 56000 104000 8000)
  execute_process(COMMAND sh -c "ulimit -v ${limit_kib} && exec \"$0\" --demo \"$1\"" ${CLI} ${OUT}/${limit_kib}
                  RESULT_VARIABLE status OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr TIMEOUT 60)
  if(status EQUAL 0)
    math(EXPR successes "${successes} + 1")
  elseif(status EQUAL 1 AND stderr MATCHES "std::bad_alloc")
    math(EXPR failures "${failures} + 1")
  elseif(NOT status EQUAL 127)
    message(FATAL_ERROR "limit ${limit_kib} KiB: expected success or an out-of-memory error, got status "
                        "'${status}'\n${stdout}${stderr}")
  endif()
endforeach()
if(failures EQUAL 0 OR successes EQUAL 0)
  message(FATAL_ERROR "the limits gave ${failures} out-of-memory errors and ${successes} successes: "
                      "the range no longer brackets the demo's memory")
endif()
