# SPDX-License-Identifier: LGPL-3.0-or-later
# Passes if every code block of the Markdown documents equals the source it announces
# (scripts/sync_doc_code.py --check), and if the check fails once a shown source changes:
# the documents are checked again in a copy of the repository whose examples/minimal.cpp
# has one more line.
execute_process(COMMAND ${PYTHON} ${SOURCE_DIR}/scripts/sync_doc_code.py --check RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "a code block of the documents differs from its source: run scripts/sync_doc_code.py")
endif()
set(copy ${WORK_DIR}/doc_code_copy)
file(REMOVE_RECURSE ${copy})
file(COPY ${SOURCE_DIR}/README.md ${SOURCE_DIR}/doc ${SOURCE_DIR}/examples DESTINATION ${copy}
     PATTERN "figures" EXCLUDE)
file(COPY ${SOURCE_DIR}/test/consumer DESTINATION ${copy}/test)
file(APPEND ${copy}/examples/minimal.cpp "// one more line\n")
execute_process(COMMAND ${PYTHON} ${SOURCE_DIR}/scripts/sync_doc_code.py --check --root ${copy}
                RESULT_VARIABLE status OUTPUT_VARIABLE output)
if(NOT status EQUAL 1 OR NOT output MATCHES "differs: README.md:[0-9]+: examples/minimal.cpp")
  message(FATAL_ERROR "the check did not report the changed examples/minimal.cpp (status ${status}):\n${output}")
endif()
