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

# Image tests: a real render written to EXR and read back with OpenImageIO, the
# illumination shaders and lights against their formulas, the pass sums of every
# example, and OCIO through a textured render.
pf_add_test(image_test LINKS pf_passes SOURCES
  image/render_exr_test.cpp
  image/illumination_image_test.cpp
  image/example_passes_test.cpp
  image/texture_color_image_test.cpp
)

# The regression suite: example renders against committed references (docs/diff.md).
add_subdirectory(regression)

# comp --verbose says where the EXR fast path was left for OpenImageIO (a dwab render).
add_test(NAME comp_cli_verbose_names_fast_path_fallbacks
  COMMAND sh -c "rm -rf \"$2\" && mkdir -p \"$2\" && \"$1\" render examples/cornell.json --resolution 16x12 --samples 1 --quiet --preview none --set outputs.compression=dwab -o \"$2/in.exr\" && \"$1\" comp \"$2/in.exr\" --verbose -q -o \"$2/out.exr\" 2>&1"
          sh $<TARGET_FILE:passforge> ${CMAKE_BINARY_DIR}/test-out/comp-verbose
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(comp_cli_verbose_names_fast_path_fallbacks PROPERTIES
  PASS_REGULAR_EXPRESSION "note: read '[^']*in.exr' through OpenImageIO, not the fast path: part 0: its compression is not none, zips or zip")
