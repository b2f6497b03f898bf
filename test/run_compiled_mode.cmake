# SPDX-License-Identifier: LGPL-3.0-or-later
# The compiled library gives the header-only frames bit for bit: examples/minimal.cpp built
# both ways (minimal, minimal_compiled) interpolates the demo's tube and helix poses.
#   -DCLI=shape_interpolate -DHEADER_ONLY=minimal -DCOMPILED=minimal_compiled -DWORK_DIR=dir
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CLI} --quiet --demo ${WORK_DIR}/demo RESULT_VARIABLE status OUTPUT_QUIET)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "shape_interpolate --demo failed")
endif()
foreach(program HEADER_ONLY COMPILED)
  execute_process(COMMAND ${${program}} ${WORK_DIR}/demo/pose_tube.obj ${WORK_DIR}/demo/pose_helix.obj
                          ${WORK_DIR}/${program}.obj RESULT_VARIABLE status ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${${program}} failed: ${err}")
  endif()
endforeach()
file(SHA256 ${WORK_DIR}/HEADER_ONLY.obj header_only)
file(SHA256 ${WORK_DIR}/COMPILED.obj compiled)
if(NOT header_only STREQUAL compiled)
  message(FATAL_ERROR "the compiled library's frame differs from the header-only one")
endif()
