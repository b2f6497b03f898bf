# SPDX-License-Identifier: LGPL-3.0-or-later
# The output promises of shape_interpolate: a planted link is never written through, no
# staging folder is left, a directory in the way of one frame leaves no frame, and two runs
# writing the same file at once leave it complete.
#   -DCLI=path -DPOSE_A=a.off -DPOSE_B=b.off -DOUT=folder
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT}/outside ${OUT}/frames/f_1.off)

function(expect_no_staging)
  file(GLOB left LIST_DIRECTORIES true ${OUT}/.shape_interpolate-* ${OUT}/frames/.shape_interpolate-*)
  if(left)
    message(FATAL_ERROR "staging folders left: ${left}")
  endif()
endfunction()

# A link planted where older versions put their temporary file, and one at the target.
file(WRITE ${OUT}/outside/victim.txt "keep")
file(CREATE_LINK ${OUT}/outside/victim.txt ${OUT}/.tmp-x.off.off SYMBOLIC)
file(CREATE_LINK ${OUT}/outside/victim.txt ${OUT}/linked.off SYMBOLIC)
foreach(target x linked)
  execute_process(COMMAND ${CLI} --t 0.5 -o ${OUT}/${target}.off ${POSE_A} ${POSE_B} RESULT_VARIABLE status
                  ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${target}: expected success, got ${status}: ${err}")
  endif()
  if(IS_SYMLINK ${OUT}/${target}.off OR NOT EXISTS ${OUT}/${target}.off)
    message(FATAL_ERROR "${target}.off is not a regular file of its own")
  endif()
endforeach()
file(READ ${OUT}/outside/victim.txt victim)
if(NOT victim STREQUAL "keep")
  message(FATAL_ERROR "a file outside the output folder was written through a link")
endif()
expect_no_staging()

# A directory in the way of frame 1: no frame is written.
execute_process(COMMAND ${CLI} --frames 3 -o ${OUT}/frames/f_%d.off ${POSE_A} ${POSE_B} RESULT_VARIABLE status
                ERROR_VARIABLE err)
if(status EQUAL 0 OR NOT err MATCHES "f_1.off: cannot be written \\(a directory is in the way\\)")
  message(FATAL_ERROR "expected a failure naming f_1.off, got ${status}: ${err}")
endif()
if(EXISTS ${OUT}/frames/f_0.off OR EXISTS ${OUT}/frames/f_2.off)
  message(FATAL_ERROR "frames were written although the run failed")
endif()
expect_no_staging()

# Two runs writing one file at once (execute_process runs its commands concurrently): the
# file is one run's complete output.
execute_process(COMMAND ${CLI} --t 0.3 -o ${OUT}/reference.off ${POSE_A} ${POSE_B})
file(READ ${OUT}/reference.off reference)
foreach(round RANGE 3)
  execute_process(COMMAND ${CLI} --t 0.3 -o ${OUT}/shared.off ${POSE_A} ${POSE_B}
                  COMMAND ${CLI} --t 0.3 -o ${OUT}/shared.off ${POSE_A} ${POSE_B} RESULTS_VARIABLE statuses)
  file(READ ${OUT}/shared.off shared)
  if(NOT statuses STREQUAL "0;0" OR NOT shared STREQUAL reference)
    message(FATAL_ERROR "concurrent runs: statuses ${statuses}, the file differs from one run's output")
  endif()
endforeach()
expect_no_staging()

# A run interrupted by SIGINT, SIGTERM or SIGHUP while it writes its frames leaves neither a
# staging folder nor a frame, and ends as the signal ends it (status 128 + signal). The run
# starts with SIGINT at its default (a shell's background job would ignore it).
foreach(signal INT TERM HUP)
  file(REMOVE_RECURSE ${OUT}/interrupted)
  file(MAKE_DIRECTORY ${OUT}/interrupted)
  execute_process(COMMAND sh -c "
    env --default-signal=INT '${CLI}' --frames 20000 -o '${OUT}/interrupted/f_%05d.off' '${POSE_A}' '${POSE_B}' &
    pid=$!
    for i in $(seq 6000); do
      set -- '${OUT}'/interrupted/.shape_interpolate-*/1000.off
      [ -e \"$1\" ] && break
      sleep 0.01
    done
    kill -${signal} $pid
    wait $pid
    echo $?" OUTPUT_VARIABLE status ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
  file(GLOB left LIST_DIRECTORIES true ${OUT}/interrupted/* ${OUT}/interrupted/.*)
  list(LENGTH left left_count)
  if(NOT status MATCHES "^[0-9]+$" OR status LESS 129 OR left_count GREATER 0)
    message(FATAL_ERROR "SIG${signal}: status ${status}, ${left_count} files or folders left")
  endif()
endforeach()
