# SPDX-License-Identifier: LGPL-3.0-or-later
add_executable(shape_interpolate shape_interpolate.cpp)
target_link_libraries(shape_interpolate PRIVATE ${shape_interpolation_library})
shape_interpolation_warnings(shape_interpolate)
if(TARGET shape_interpolation_tinygltf)
  target_link_libraries(shape_interpolate PRIVATE shape_interpolation_tinygltf) # --glb, demo's helix.glb
endif()
set_target_properties(shape_interpolate PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
install(TARGETS shape_interpolate RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(custom_registration custom_registration.cpp)
target_link_libraries(custom_registration PRIVATE ${shape_interpolation_library})
shape_interpolation_warnings(custom_registration)

# render_filmstrip: offscreen pictures of meshes (OSMesa) tiled into one PNG (stb_image_write).
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
  pkg_check_modules(STB QUIET IMPORTED_TARGET stb)
endif()
if(TARGET PkgConfig::OSMESA AND TARGET PkgConfig::STB)
  message(STATUS "render_filmstrip: OSMesa and stb found")
  add_executable(render_filmstrip render_filmstrip.cpp)
  target_link_libraries(render_filmstrip PRIVATE ${shape_interpolation_library} PkgConfig::OSMESA
                                                 PkgConfig::STB)
  shape_interpolation_warnings(render_filmstrip)
  set_target_properties(render_filmstrip PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  install(TARGETS render_filmstrip RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
else()
  message(STATUS "render_filmstrip: not built (needs OSMesa and stb: libosmesa6-dev libstb-dev)")
endif()

# The shape space of k poses (control polygon) and constrained interpolation (edge scales).
foreach(example shape_space constrained_scaling)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE ${shape_interpolation_library})
  shape_interpolation_warnings(${example})
endforeach()

# minimal: the README's first example (read two poses, write the frame halfway), built
# header-only, and as minimal_compiled with the compiled library.
add_executable(minimal minimal.cpp)
target_link_libraries(minimal PRIVATE Shape_interpolation::Shape_interpolation)
shape_interpolation_warnings(minimal)
if(TARGET Shape_interpolation_compiled)
  add_executable(minimal_compiled minimal.cpp)
  target_link_libraries(minimal_compiled PRIVATE Shape_interpolation::Compiled)
  shape_interpolation_warnings(minimal_compiled)
endif()

# animation: the tutorial's coherent path over t in [0, 1] (numbered OBJ files, and an
# animated .glb with TinyGLTF) and its extrapolation beyond the poses.
add_executable(animation animation.cpp)
target_link_libraries(animation PRIVATE ${shape_interpolation_library})
shape_interpolation_warnings(animation)
if(TARGET shape_interpolation_tinygltf)
  target_link_libraries(animation PRIVATE shape_interpolation_tinygltf) # animation.glb
endif()
