# SPDX-License-Identifier: LGPL-3.0-or-later
# The --glb animation of shape_interpolate, written frame by frame as the frames are made:
# a well-formed .glb (its header, JSON and BIN chunks agree; frame 0 is the mesh, every
# further frame a morph target; the step animation has a time per frame), no partial file
# or staging folder left; and a run interrupted while it writes the frames leaves nothing.
#   -DCLI=path -DPOSE_A=a.off -DPOSE_B=b.off -DOUT=folder
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT}/interrupted)
set(glb ${OUT}/anim.glb)
execute_process(COMMAND ${CLI} --frames 5 --glb ${glb} -o ${OUT}/f_%d.off ${POSE_A} ${POSE_B}
                RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "expected success, got ${status}: ${err}")
endif()

# The little-endian 32-bit unsigned integer at `offset` of the .glb.
function(read_uint32 offset var)
  file(READ ${glb} hex OFFSET ${offset} LIMIT 4 HEX)
  set(value "")
  foreach(byte 6 4 2 0)
    string(SUBSTRING "${hex}" ${byte} 2 digits)
    string(APPEND value ${digits})
  endforeach()
  math(EXPR value "0x${value}")
  set(${var} ${value} PARENT_SCOPE)
endfunction()
function(expect what actual expected)
  if(NOT "${actual}" STREQUAL "${expected}")
    message(FATAL_ERROR "${what}: ${actual}, expected ${expected}")
  endif()
endfunction()

file(SIZE ${glb} size)
file(READ ${glb} magic LIMIT 4 HEX)
expect("magic" "${magic}" "676c5446") # "glTF"
read_uint32(4 version)
expect("version" ${version} 2)
read_uint32(8 length)
expect("length in the header" ${length} ${size})
read_uint32(12 json_length)
read_uint32(16 json_type)
expect("JSON chunk type" ${json_type} 1313821514) # "JSON"
file(READ ${glb} json OFFSET 20 LIMIT ${json_length})
math(EXPR bin_start "20 + ${json_length}")
read_uint32(${bin_start} bin_length)
math(EXPR bin_type_at "${bin_start} + 4")
read_uint32(${bin_type_at} bin_type)
expect("BIN chunk type" ${bin_type} 5130562) # "BIN\0"
math(EXPR end "${bin_start} + 8 + ${bin_length}")
expect("end of the BIN chunk" ${end} ${size})
string(JSON byte_length GET "${json}" buffers 0 byteLength)
expect("buffer byteLength" ${byte_length} ${bin_length})
string(JSON targets LENGTH "${json}" meshes 0 primitives 0 targets)
expect("morph targets" ${targets} 4)
string(JSON input GET "${json}" animations 0 samplers 0 input)
string(JSON times GET "${json}" accessors ${input} count)
expect("animation times" ${times} 5)
string(JSON views LENGTH "${json}" bufferViews)
math(EXPR last "${views} - 1")
foreach(v RANGE ${last})
  string(JSON view_length GET "${json}" bufferViews ${v} byteLength)
  string(JSON view_offset ERROR_VARIABLE no_offset GET "${json}" bufferViews ${v} byteOffset)
  if(no_offset)
    set(view_offset 0)
  endif()
  math(EXPR view_end "${view_offset} + ${view_length}")
  if(view_end GREATER bin_length)
    message(FATAL_ERROR "buffer view ${v} ends at ${view_end}, after the buffer's ${bin_length} bytes")
  endif()
endforeach()
file(GLOB left LIST_DIRECTORIES true ${OUT}/.shape_interpolate-* ${OUT}/*.partial)
if(left)
  message(FATAL_ERROR "left behind: ${left}")
endif()

# SIGINT while the frames are written (the .glb's data file is then in the staging folder
# too): nothing is left.
execute_process(COMMAND sh -c "
  env --default-signal=INT '${CLI}' --frames 20000 --glb '${OUT}/interrupted/a.glb' \
      -o '${OUT}/interrupted/f_%05d.off' '${POSE_A}' '${POSE_B}' &
  pid=$!
  for i in $(seq 6000); do
    set -- '${OUT}'/interrupted/.shape_interpolate-*/1000.off
    [ -e \"$1\" ] && break
    sleep 0.01
  done
  set -- '${OUT}'/interrupted/.shape_interpolate-*/0.glb.bin.partial
  [ -e \"$1\" ] || echo 'no data file'
  kill -INT $pid
  wait $pid
  echo $?" OUTPUT_VARIABLE status ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
file(GLOB left LIST_DIRECTORIES true ${OUT}/interrupted/* ${OUT}/interrupted/.*)
list(LENGTH left left_count)
if(NOT status MATCHES "^[0-9]+$" OR status LESS 129 OR left_count GREATER 0)
  message(FATAL_ERROR "SIGINT: status ${status}, ${left_count} files or folders left: ${left}")
endif()
