# SPDX-License-Identifier: LGPL-3.0-or-later
# The add-on and the module installed as doc/python.md says (its install line, run from outside
# the source tree), into an isolated Blender profile
# (BLENDER_USER_CONFIG, BLENDER_USER_SCRIPTS under WORK_DIR), then examples/blender/shape_keys.py
# run with them under --factory-startup (CTest:
# example_blender_shape_keys). -DBLENDER=... -DSOURCE_DIR=... -DMODULE=the module's file -DWORK_DIR=...
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR}/scripts/addons/modules)
file(COPY ${MODULE} DESTINATION ${WORK_DIR}/scripts/addons/modules)
set(ENV{BLENDER_USER_CONFIG} ${WORK_DIR}/config)
set(ENV{BLENDER_USER_SCRIPTS} ${WORK_DIR}/scripts)
set(ENV{PYTHONDONTWRITEBYTECODE} 1)

function(check_run what)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${what}: exit status ${status}\n${output}")
  endif()
endfunction()

# The install line of doc/python.md, run by the shell with SI the source tree.
file(STRINGS ${SOURCE_DIR}/doc/python.md install_line REGEX "^blender -b --python-expr .*addon_install")
if(NOT install_line)
  message(FATAL_ERROR "doc/python.md has no line 'blender -b --python-expr ...addon_install...'")
endif()
string(REPLACE "\\;" ";" install_line "${install_line}")  # file(STRINGS) escapes the semicolons
set(ENV{SI} ${SOURCE_DIR})
execute_process(COMMAND sh -c "${install_line}"
                WORKING_DIRECTORY ${WORK_DIR} RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
check_run("installing the add-on")
if(NOT EXISTS ${WORK_DIR}/scripts/addons/shape_interpolation_keys.py)
  message(FATAL_ERROR "the install line of doc/python.md installed no add-on:\n${install_line}\n${output}")
endif()
execute_process(COMMAND ${BLENDER} -b --factory-startup --python-exit-code 1
                        --python ${SOURCE_DIR}/examples/blender/shape_keys.py --
                        ${SOURCE_DIR}/test/data/strip_a.off ${SOURCE_DIR}/test/data/strip_b.off --mix 0.5
                        --inbetweens 3 --save ${WORK_DIR}/strip.blend
                WORKING_DIRECTORY ${WORK_DIR} RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
check_run("examples/blender/shape_keys.py")
set(expected "keys: Basis, Basis > strip_b 1/4, Basis > strip_b 2/4, Basis > strip_b 3/4, strip_b, Mix strip_b 0.50")
string(FIND "${output}" "${expected}" found)
if(found EQUAL -1 OR NOT EXISTS ${WORK_DIR}/strip.blend)
  message(FATAL_ERROR "expected '${expected}' and ${WORK_DIR}/strip.blend, got:\n${output}")
endif()
message(STATUS "blender example: ${expected}")
