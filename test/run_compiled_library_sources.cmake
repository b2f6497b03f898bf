# SPDX-License-Identifier: LGPL-3.0-or-later
# Every header whose definitions are in a *_impl.h file (it includes
# internal/Compiled_definitions.h) is included by src/Shape_interpolation.cpp, so that the
# compiled library defines its functions.
#   -DSOURCE_DIR=...
file(GLOB_RECURSE headers RELATIVE ${SOURCE_DIR}/include ${SOURCE_DIR}/include/Shape_interpolation/*.h)
file(READ ${SOURCE_DIR}/src/Shape_interpolation.cpp library_source)
set(missing "")
foreach(header ${headers})
  if(header MATCHES "_impl\\.h$" OR header MATCHES "Compiled_definitions\\.h$")
    continue()
  endif()
  file(READ ${SOURCE_DIR}/include/${header} text)
  string(FIND "${text}" "#include <Shape_interpolation/internal/Compiled_definitions.h>" uses)
  string(FIND "${library_source}" "#include <${header}>" included)
  if(uses GREATER -1 AND included EQUAL -1)
    list(APPEND missing ${header})
  endif()
endforeach()
if(missing)
  message(FATAL_ERROR "src/Shape_interpolation.cpp does not include: ${missing}")
endif()
