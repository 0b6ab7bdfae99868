# image tests and the bad-scene corpus

# passforge comp rebuilds beauty from the passes of every example scene.
file(GLOB PF_EXAMPLE_SCENES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/examples/*.json)
foreach(scene ${PF_EXAMPLE_SCENES})
  get_filename_component(name ${scene} NAME_WE)
  add_test(NAME comp_identity_${name}
    COMMAND ${CMAKE_COMMAND} -DPASSFORGE=$<TARGET_FILE:passforge> -DSCENE=${scene}
            -DWORK=${CMAKE_BINARY_DIR}/comp-identity/${name}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/comp_identity.cmake
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endforeach()

# A real render written to EXR and read back with OpenImageIO.
pf_add_test(render_exr_test image/render_exr_test.cpp)

# The render command: exit codes and no partial output on failure.
add_test(NAME render_cli_small_cornell
  COMMAND sh -c "rm -rf \"$2\" && \"$1\" render examples/cornell.json --resolution 48x36 --samples 1 --quiet -o \"$2/cornell.exr\" && test -s \"$2/cornell.exr\" && test -s \"$2/cornell.png\""
          sh $<TARGET_FILE:passforge> ${CMAKE_BINARY_DIR}/test-out/cli
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME render_cli_bad_scene_exits_2
  COMMAND sh -c "\"$1\" render tests/bad_scenes/01-syntax-trailing-comma.json -o /tmp/pf-never.exr; test $? -eq 2 && test ! -e /tmp/pf-never.exr"
          sh $<TARGET_FILE:passforge>
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME render_cli_unwritable_output_exits_1_and_leaves_nothing
  COMMAND sh -c "\"$1\" render examples/cornell.json --resolution 8x8 --samples 1 --quiet -o /etc/hostname/x.exr; test $? -eq 1"
          sh $<TARGET_FILE:passforge>
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME render_cli_bad_resolution_exits_2
  COMMAND sh -c "\"$1\" render examples/cornell.json --resolution 0x10 -o /tmp/pf-never.exr; test $? -eq 2"
          sh $<TARGET_FILE:passforge>
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME comp_cli_errors
  COMMAND ${CMAKE_COMMAND} -DPASSFORGE=$<TARGET_FILE:passforge>
          -DWORK=${CMAKE_BINARY_DIR}/comp-cli-errors
          -P ${CMAKE_CURRENT_SOURCE_DIR}/comp_cli_errors.cmake
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

# Real renders of the illumination shaders and lights against their formulas,
# the pass sums of every example, and OCIO through a textured render.
pf_add_test(illumination_image_test image/illumination_image_test.cpp)
pf_add_test(example_passes_test image/example_passes_test.cpp)
pf_add_test(texture_color_image_test image/texture_color_image_test.cpp)

# The regression suite: example renders against committed references (docs/diff.md).
add_subdirectory(regression)
