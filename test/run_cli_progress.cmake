# SPDX-License-Identifier: LGPL-3.0-or-later
# The standard error of shape_interpolate on success: no progress on a file without
# --progress, one line per update with it, nothing with --quiet, and always (unless --quiet)
# a last line naming what was written; --quiet with --progress is a usage error.
#   -DCLI=path -DPOSE_A=a.off -DPOSE_B=b.off -DOUT=folder [-DGLB=ON]
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})

# Runs the program with `ARGN`, its standard error written to a file (not a terminal), and
# sets `out` and `err` to its standard output and error; a failure unless it succeeds.
function(run_ok)
  execute_process(COMMAND ${CLI} ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE stdout ERROR_FILE ${OUT}/stderr.txt)
  file(READ ${OUT}/stderr.txt stderr)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${ARGN}: expected success, got status ${status}\n${stdout}${stderr}")
  endif()
  set(out "${stdout}" PARENT_SCOPE)
  set(err "${stderr}" PARENT_SCOPE)
endfunction()

function(expect_equal what actual expected)
  if(NOT actual STREQUAL expected)
    message(FATAL_ERROR "${what}: expected\n'${expected}'\ngot\n'${actual}'")
  endif()
endfunction()

# No --progress: the summary alone.
run_ok(--frames 3 -o ${OUT}/plain_%d.off ${POSE_A} ${POSE_B})
expect_equal("without --progress" "${err}" "wrote 3 frames to ${OUT}/plain_0.off .. ${OUT}/plain_2.off\n")
expect_equal("without --progress, stdout" "${out}" "")
run_ok(--t 0.5 --timings -o ${OUT}/single.obj ${POSE_A} ${POSE_B})
expect_equal("one frame" "${err}" "wrote ${OUT}/single.obj and the timings to the standard output\n")
if(NOT out MATCHES "^{\"vertices\": ")
  message(FATAL_ERROR "--timings: no JSON on the standard output:\n${out}")
endif()

# --progress on a file: the phases (the path's with the share of its work done), then the
# frames (the first, the last and at most one a second between them), then the summary.
run_ok(--progress --frames 4 -o ${OUT}/progress_%02d.obj ${POSE_A} ${POSE_B})
if(err MATCHES "\r")
  message(FATAL_ERROR "--progress on a file rewrites lines in place:\n${err}")
endif()
set(path_share "coherent path of 41 samples: [0-9]+ %, [0-9.]+ s elapsed(, about [0-9.]+ s left)?\n")
set(expected "^preprocessing \\.\\.\\.\npreprocessing: [0-9.]+ s\ncoherent path of 41 samples \\.\\.\\.\n")
string(APPEND expected "(${path_share})+coherent path of 41 samples: [0-9.]+ s\n")
string(APPEND expected "frame 1 of 4, [0-9.]+ s elapsed, about [0-9.]+ s left\n(frame [23] of 4, [^\n]+\n)*")
string(APPEND expected "frame 4 of 4, [0-9.]+ s elapsed\n")
string(APPEND expected "wrote 4 frames to [^\n]*/progress_00\\.obj \\.\\. [^\n]*/progress_03\\.obj\n$")
if(NOT err MATCHES "${expected}")
  message(FATAL_ERROR "--progress: the standard error does not match\n${expected}\n${err}")
endif()
if(NOT err MATCHES "samples: 100 %")
  message(FATAL_ERROR "--progress: the path's progress does not reach 100 %:\n${err}")
endif()
run_ok(--progress --frames 3 --independent-frames --timings ${POSE_A} ${POSE_B})
if(NOT err MATCHES "^preprocessing \\.\\.\\.\npreprocessing: [^\n]+\nframe 1 of 3, [^\n]+\n(frame 2 of 3, [^\n]+\n)?frame 3 of 3, [^\n]+\nwrote the timings to the standard output\n$")
  message(FATAL_ERROR "--progress --independent-frames: unexpected standard error\n${err}")
endif()

# --quiet: nothing on the standard error, the same outputs.
run_ok(--quiet --frames 3 -o ${OUT}/quiet_%d.off ${POSE_A} ${POSE_B})
expect_equal("--quiet" "${err}" "")
foreach(f 0 1 2)
  file(READ ${OUT}/plain_${f}.off plain)
  file(READ ${OUT}/quiet_${f}.off quiet)
  if(NOT plain STREQUAL quiet)
    message(FATAL_ERROR "--quiet changes frame ${f}")
  endif()
endforeach()
run_ok(--quiet --timings ${POSE_A} ${POSE_B})
expect_equal("--quiet --timings" "${err}" "")
if(NOT out MATCHES "^{\"vertices\": ")
  message(FATAL_ERROR "--quiet --timings: no JSON on the standard output:\n${out}")
endif()

# The animated glTF binary in the summary.
if(GLB)
  run_ok(--frames 3 --glb ${OUT}/anim.glb -o ${OUT}/glb_%d.off ${POSE_A} ${POSE_B})
  expect_equal("--glb" "${err}" "wrote 3 frames to ${OUT}/glb_0.off .. ${OUT}/glb_2.off and ${OUT}/anim.glb (3 frames)\n")
  run_ok(--frames 3 --glb ${OUT}/alone.glb ${POSE_A} ${POSE_B})
  expect_equal("--glb alone" "${err}" "wrote ${OUT}/alone.glb (3 frames)\n")
endif()

# --quiet with --progress: a one-line usage error, no output.
execute_process(COMMAND ${CLI} --quiet --progress --frames 3 -o ${OUT}/both_%d.off ${POSE_A} ${POSE_B}
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 2 OR NOT err MATCHES "^shape_interpolate: error: [^\n]*--quiet[^\n]*--progress[^\n]*--help[^\n]*\n$")
  message(FATAL_ERROR "--quiet --progress: expected one usage error line and status 2, got ${status}:\n${err}")
endif()
if(EXISTS ${OUT}/both_0.off)
  message(FATAL_ERROR "--quiet --progress wrote a frame")
endif()
