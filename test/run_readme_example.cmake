# SPDX-License-Identifier: LGPL-3.0-or-later
# Passes if the first C++ block of README.md's section "## Use" is examples/minimal.cpp,
# byte for byte (the README shows the program CTest builds and runs as example_minimal).
file(READ ${SOURCE_DIR}/README.md readme)
file(READ ${SOURCE_DIR}/examples/minimal.cpp program)
string(FIND "${readme}" "\n## Use" use_section)
if(use_section EQUAL -1)
  message(FATAL_ERROR "README.md has no section \"## Use\"")
endif()
string(SUBSTRING "${readme}" ${use_section} -1 readme)
string(FIND "${readme}" "```cpp\n" block_begin)
if(block_begin EQUAL -1)
  message(FATAL_ERROR "README.md's section \"## Use\" has no ```cpp block")
endif()
math(EXPR block_begin "${block_begin} + 7")
string(SUBSTRING "${readme}" ${block_begin} -1 readme)
string(FIND "${readme}" "```" block_end)
string(SUBSTRING "${readme}" 0 ${block_end} block)
if(NOT block STREQUAL program)
  file(WRITE ${WORK_DIR}/readme_block.cpp "${block}")
  message(FATAL_ERROR "the first C++ block of README.md's \"## Use\" differs from examples/minimal.cpp "
                      "(the block is in ${WORK_DIR}/readme_block.cpp; diff it with the program)")
endif()
