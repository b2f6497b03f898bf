# SPDX-License-Identifier: LGPL-3.0-or-later
# shape_interpolate's coherent path follows the refinement asked for: --refinement none
# writes other frames than the default along the demo's tube wound into a helix.
#   -DCLI=path -DOUT=folder
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${CLI} --demo ${OUT}/demo --quiet RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "--demo failed with ${status}: ${err}")
endif()
foreach(refinement none wedge+gauss-newton)
  execute_process(COMMAND ${CLI} --frames 5 --refinement ${refinement} --quiet -o ${OUT}/${refinement}_%d.obj
                          ${OUT}/demo/pose_tube.obj ${OUT}/demo/pose_helix.obj RESULT_VARIABLE status ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "--refinement ${refinement} failed with ${status}: ${err}")
  endif()
endforeach()
file(READ ${OUT}/none_2.obj none)
file(READ ${OUT}/wedge+gauss-newton_2.obj default)
if(none STREQUAL default)
  message(FATAL_ERROR "the path's frames with --refinement none equal the default's")
endif()
file(READ ${OUT}/none_0.obj none_first)
file(READ ${OUT}/wedge+gauss-newton_0.obj default_first)
if(NOT none_first STREQUAL default_first)
  message(FATAL_ERROR "the first frame (the first pose) differs between the refinements")
endif()
