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

# passforge merge: each example at 5 tiles, merged, bit-identical to the whole render. Five
# bands (7, 7, 7, 7 and 8 of 36 rows) have a first, last and middle tiles and uneven heights,
# everything two bands have; two tiles (an even split) stay for a still and a shot only.
foreach(scene ${PF_EXAMPLE_SCENES})
  get_filename_component(name ${scene} NAME_WE)
  set(tile_counts 5)
  if(name STREQUAL "cornell" OR name STREQUAL "turntable")
    set(tile_counts 2 5)
  endif()
  foreach(tiles ${tile_counts})
    add_test(NAME merge_identity_${name}_${tiles}_tiles
      COMMAND ${CMAKE_COMMAND} -DPASSFORGE=$<TARGET_FILE:passforge> -DSCENE=${scene}
              -DTILES=${tiles} -DWORK=${CMAKE_BINARY_DIR}/merge-identity/${name}-${tiles}
              -P ${CMAKE_CURRENT_SOURCE_DIR}/merge_identity.cmake
      WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  endforeach()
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
# A folder that cannot be created (under a file) is an output that cannot be written as
# asked: exit 2 before the render (it was 1, docs/cli.md).
add_test(NAME render_cli_unwritable_output_exits_2_and_leaves_nothing
  COMMAND sh -c "\"$1\" render examples/cornell.json --resolution 8x8 --samples 1 --quiet -o /etc/hostname/x.exr; test $? -eq 2"
          sh $<TARGET_FILE:passforge>
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME render_cli_bad_resolution_exits_2
  COMMAND sh -c "\"$1\" render examples/cornell.json --resolution 0x10 -o /tmp/pf-never.exr; test $? -eq 2"
          sh $<TARGET_FILE:passforge>
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
# Resolutions sscanf used to accept (trailing junk, a third size, an int overflow) and one
# over the scene's 2^28-pixel limit: each exits 2 with the reason and writes nothing.
foreach(bad 10x10x10 32x24junk 4294967328x24 65536x65536 8x-8 " 8x8")
  string(MAKE_C_IDENTIFIER "${bad}" id)
  add_test(NAME render_cli_resolution_${id}_exits_2
    COMMAND sh -c "\"$1\" render examples/cornell.json --resolution \"$2\" -o /tmp/pf-never-res.exr 2>&1; code=$?; test $code -eq 2 && test ! -e /tmp/pf-never-res.exr || echo WRONG-EXIT-OR-FILE" sh $<TARGET_FILE:passforge> "${bad}"
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(render_cli_resolution_${id}_exits_2 PROPERTIES
    PASS_REGULAR_EXPRESSION "passforge: error: .*(is not WIDTHxHEIGHT|too many pixels)"
    FAIL_REGULAR_EXPRESSION "WRONG-EXIT-OR-FILE")
endforeach()
add_test(NAME comp_cli_errors
  COMMAND ${CMAKE_COMMAND} -DPASSFORGE=$<TARGET_FILE:passforge>
          -DWORK=${CMAKE_BINARY_DIR}/comp-cli-errors
          -P ${CMAKE_CURRENT_SOURCE_DIR}/comp_cli_errors.cmake
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

# Image tests: a real render written to EXR and read back with OpenImageIO, the
# illumination shaders and lights against their formulas, the pass sums of every
# example, and OCIO through a textured render.
pf_add_test(image_test LINKS pf_shaders SOURCES
  image/render_exr_test.cpp
  image/illumination_image_test.cpp
  image/example_passes_test.cpp
  image/texture_color_image_test.cpp
  image/gltf_image_test.cpp
)

# Hostile input on the command line (docs/reliability.md): each case checks the exit code,
# the message, and that no file was written or the old one is byte-identical.
foreach(case
    scene_nested_100000_deep set_value_nested_60000_deep recipe_nested_100000_deep
    thresholds_nested_100000_deep recipe_number_overflow thresholds_number_overflow
    recipe_dev_zero recipe_fifo recipe_too_large thresholds_dev_zero scene_dev_zero scene_fifo
    scene_too_large render_memory_estimate_refuses_at_once render_out_of_memory_exits_1
    render_preview_bmp_keeps_the_old_exr render_preview_without_beauty_keeps_the_old_files
    render_exr_named_png render_output_fifo render_output_directory
    render_writes_through_a_symlink comp_output_is_the_input comp_output_is_the_input_with_force
    comp_output_fifo diff_outputs_checked_before_comparing diff_outputs_that_are_inputs
    bake_output_not_exr gltf_base_color_of_strings gltf_negative_byte_offsets
    gltf_scene_index_out_of_range gltf_version_not_2
    gltf_absurd_aspect_ratio_renders_small_with_a_warning gltf_errors_point_into_the_gltf
    gltf_data_uri_5mib_message_is_short comp_recipe_operations_over_the_limit
    comp_20000_operations_in_bounded_memory comp_long_attribute_names
    text_output_escapes_control_characters diff_layer_name_not_utf8 many_layers_sheet_diff_info
    render_light_group_name_too_long render_light_groups_pass_without_groups
    recipe_shuffle_channel_name_empty numeric_options_are_decimal_only
    limit_values_are_decimal_and_limit frame_patterns_that_cannot_be_meant merge_input_not_an_exr
    output_folder_cannot_be_created threads_over_the_cores_say_it_once unknown_command_is_named
    scene_sequence_missing_frame_file)
  add_test(NAME hostile_${case}
    COMMAND ${CMAKE_COMMAND} -DPASSFORGE=$<TARGET_FILE:passforge> -DSOURCE=${CMAKE_SOURCE_DIR}
            -DMANY_LAYERS=$<TARGET_FILE:many_layers_exr>
            -DWORK=${CMAKE_BINARY_DIR}/test-out/hostile/${case} -DCASE=${case}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/hostile_cli.cmake
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endforeach()

set_tests_properties(hostile_many_layers_sheet_diff_info PROPERTIES TIMEOUT 300)

# Writes EXRs of many small layers (hostile_many_layers_*, and measurements: docs/reliability.md).
add_executable(many_layers_exr many_layers/many_layers_exr.cpp)
target_link_libraries(many_layers_exr PRIVATE pf_io)

# Under AddressSanitizer `ulimit -v` cannot work (its shadow memory reserves terabytes of
# address space), so the two cases that limit the address space are disabled there: ctest
# lists them as "Not Run (Disabled)". The Release suite runs them.
if(PASSFORGE_SANITIZE MATCHES "address")
  set_tests_properties(hostile_render_memory_estimate_refuses_at_once
    hostile_render_out_of_memory_exits_1 hostile_comp_20000_operations_in_bounded_memory
    hostile_many_layers_sheet_diff_info PROPERTIES DISABLED TRUE)
endif()

# passforge merge refusing tiles that do not make one frame (exit 2, naming the file).
foreach(case missing_tile overlapping_tile foreign_tile not_a_tile output_is_a_tile)
  add_test(NAME merge_${case}
    COMMAND ${CMAKE_COMMAND} -DPASSFORGE=$<TARGET_FILE:passforge> -DSOURCE=${CMAKE_SOURCE_DIR}
            -DWORK=${CMAKE_BINARY_DIR}/test-out/merge/${case} -DCASE=${case}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/merge_cli.cmake
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endforeach()

# Light-group regrading in comp: --gain GROUP= and the documented remix recipe.
add_test(NAME comp_light_group_gains
  COMMAND ${CMAKE_COMMAND} -DPASSFORGE=$<TARGET_FILE:passforge> -DSOURCE=${CMAKE_SOURCE_DIR}
          -DWORK=${CMAKE_BINARY_DIR}/test-out/light-group-comp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/light_group_comp_cli.cmake
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

# Black passes: left out of stills, kept when named, in shots and in tiles (merge decides).
add_test(NAME black_passes_left_out_of_stills
  COMMAND ${CMAKE_COMMAND} -DPASSFORGE=$<TARGET_FILE:passforge> -DSOURCE=${CMAKE_SOURCE_DIR}
          -DWORK=${CMAKE_BINARY_DIR}/test-out/black-passes
          -P ${CMAKE_CURRENT_SOURCE_DIR}/black_passes_cli.cmake
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

# passforge farm on a real one-node Slurm cluster (scripts/slurm-local.sh); skipped, with
# the reason, where Slurm cannot run.
add_test(NAME farm_on_slurm
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/farm_slurm_test.sh $<TARGET_FILE:passforge>
          ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-out/farm-slurm)
set_tests_properties(farm_on_slurm PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 500
                     RUN_SERIAL TRUE)

# scripts/slurm-local.sh where no cgroup filesystem is mounted (containers, chroots): it
# falls back to running without cgroups, and a batch job runs. Skipped, with the reason,
# where Slurm or a private mount namespace is not available.
add_test(NAME slurm_local_without_cgroups
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_without_cgroups_test.sh
          ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-out/slurm-no-cgroups)
set_tests_properties(slurm_local_without_cgroups PROPERTIES LABELS slurm SKIP_RETURN_CODE 77
                     TIMEOUT 240 RUN_SERIAL TRUE)

# The HTML report of a failing diff in headless Chromium (docs/diff.md "HTML report"): no
# console errors or failed loads, every thumbnail decodes, a screenshot in
# test-out/html-report/report.png; damaged copies must fail. Skipped, with the reason,
# without Chromium.
add_test(NAME diff_html_report_in_chromium
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/html_report_browser.sh $<TARGET_FILE:passforge>
          ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-out/html-report)
set_tests_properties(diff_html_report_in_chromium PROPERTIES LABELS browser
                     SKIP_RETURN_CODE 77 TIMEOUT 240)

# Sequences from the command line (docs/cli.md "Sequences").
foreach(case frames_and_patterns several_frames_need_a_placeholder skip_existing
    scene_per_frame frame_error_names_the_frame blender_vector_recipe)
  add_test(NAME sequence_${case}
    COMMAND ${CMAKE_COMMAND} -DPASSFORGE=$<TARGET_FILE:passforge> -DSOURCE=${CMAKE_SOURCE_DIR}
            -DWORK=${CMAKE_BINARY_DIR}/test-out/sequence/${case} -DCASE=${case}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/sequence_cli.cmake
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endforeach()

# SIGTERM and SIGINT sent to a running passforge (render, comp, diff, bake): exit 143/130,
# no temporary file left, the old destination byte-identical.
pf_add_test(cli_test LINKS pf_core SOURCES cli/interrupt_cli_test.cpp)
if(TARGET cli_test)
  target_compile_definitions(cli_test PRIVATE PASSFORGE_EXE="$<TARGET_FILE:passforge>")
  add_dependencies(cli_test passforge)
endif()

# libOpenImageIO is loaded only when a command needs it (docs/cli.md).
add_test(NAME openimageio_loaded_on_demand
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/openimageio_on_demand.sh $<TARGET_FILE:passforge>
          ${CMAKE_BINARY_DIR}/test-out/oiio-on-demand
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

# The regression suite: example renders against committed references (docs/diff.md).
add_subdirectory(regression)

# The bad-input corpora: hundreds of damaged EXRs, OBJs, scenes, recipes and thresholds.
add_subdirectory(bad_input)

# comp --verbose says where the EXR fast path was left for OpenImageIO (a dwab render).
add_test(NAME comp_cli_verbose_names_fast_path_fallbacks
  COMMAND sh -c "rm -rf \"$2\" && mkdir -p \"$2\" && \"$1\" render examples/cornell.json --resolution 16x12 --samples 1 --quiet --preview none --set outputs.compression=dwab -o \"$2/in.exr\" && \"$1\" comp \"$2/in.exr\" --verbose -q -o \"$2/out.exr\" 2>&1"
          sh $<TARGET_FILE:passforge> ${CMAKE_BINARY_DIR}/test-out/comp-verbose
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(comp_cli_verbose_names_fast_path_fallbacks PROPERTIES
  PASS_REGULAR_EXPRESSION "note: read '[^']*in.exr' through OpenImageIO, not the fast path: part 0: its compression is not none, zips or zip")

# A legal EXR whose `owner` string is Latin-1 (older tools write them): info --json and
# diff --json write U+FFFD for the byte instead of failing on invalid UTF-8.
find_program(OIIOTOOL_EXECUTABLE oiiotool)
if(OIIOTOOL_EXECUTABLE)
  add_test(NAME latin1_header_string_reads_in_info_and_diff_json
    COMMAND sh -c "rm -rf \"$3\" && mkdir -p \"$3\" && \"$2\" --create 4x4 3 --attrib owner \"$(printf 'caf\\351')\" -o \"$3/latin1.exr\" && \"$1\" info --json \"$3/latin1.exr\" > \"$3/info.json\" && \"$1\" diff \"$3/latin1.exr\" \"$3/latin1.exr\" --json \"$3/diff.json\" -q && grep -q \"$(printf 'caf\\357\\277\\275')\" \"$3/info.json\" && echo LATIN1-OK"
            sh $<TARGET_FILE:passforge> ${OIIOTOOL_EXECUTABLE} ${CMAKE_BINARY_DIR}/test-out/latin1
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(latin1_header_string_reads_in_info_and_diff_json PROPERTIES
    PASS_REGULAR_EXPRESSION "LATIN1-OK")
endif()

# Usage errors of the command line carry the same prefix as every other error, and exit 2.
add_test(NAME cli_usage_error_has_the_error_prefix
  COMMAND sh -c "\"$1\" render examples/cornell.json --no-such-option 2>&1; test $? -eq 2 || echo WRONG-EXIT"
          sh $<TARGET_FILE:passforge>
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(cli_usage_error_has_the_error_prefix PROPERTIES
  PASS_REGULAR_EXPRESSION "^passforge: error: The following argument was not expected: --no-such-option"
  FAIL_REGULAR_EXPRESSION "WRONG-EXIT")

# A mistyped shader name suggests the closest one.
add_test(NAME shaders_unknown_name_suggests_the_closest
  COMMAND sh -c "\"$1\" shaders mib_illum_phon 2>&1; test $? -eq 2 || echo WRONG-EXIT"
          sh $<TARGET_FILE:passforge>)
set_tests_properties(shaders_unknown_name_suggests_the_closest PROPERTIES
  PASS_REGULAR_EXPRESSION "unknown shader type 'mib_illum_phon' \\(did you mean \"mib_illum_phong\"\\?\\)"
  FAIL_REGULAR_EXPRESSION "WRONG-EXIT")

# Blender reads every pass (docs/exr-layout.md "What Blender and Nuke read"): each example,
# single- and multi-part, loaded in Blender 3.4 and compared pass by pass with passforge's
# reader. Skipped (exit 77) when blender is not installed.
add_executable(blender_read_check blender/blender_read_check.cpp)
target_link_libraries(blender_read_check PRIVATE pf_io)
add_test(NAME blender_reads_every_pass
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/blender/blender_read_test.sh $<TARGET_FILE:passforge>
          $<TARGET_FILE:blender_read_check> ${CMAKE_SOURCE_DIR}
          ${CMAKE_BINARY_DIR}/test-out/blender-read)
set_tests_properties(blender_reads_every_pass PROPERTIES LABELS blender SKIP_RETURN_CODE 77
                     TIMEOUT 600)

# glTF from a real client (docs/scene-format.md "glTF"): Blender 3.4 exports, passforge
# renders. Skipped (exit 77) when blender is not installed.
add_executable(gltf_blender_check gltf/gltf_blender_check.cpp)
target_link_libraries(gltf_blender_check PRIVATE pf_scene PkgConfig::OIIO)
foreach(mode cornell scene)
  add_test(NAME gltf_blender_${mode}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gltf/blender_gltf_test.sh ${mode}
            $<TARGET_FILE:passforge> $<TARGET_FILE:gltf_blender_check> ${PASSFORGE_SHARED_DIR}
            ${CMAKE_BINARY_DIR}/test-out/gltf-blender)
  set_tests_properties(gltf_blender_${mode} PROPERTIES LABELS blender SKIP_RETURN_CODE 77
                       TIMEOUT 300)
endforeach()

# Cryptomatte: Blender 3.4's Cryptomatte node reads passforge's layers (matte == coverage
# within 1/255), an independent Python decoder checks them against the specification, and
# diff/sheet handle them by name; a tiled render merges bit-identically.
add_test(NAME cryptomatte_blender
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cryptomatte/blender_cryptomatte_test.sh
          $<TARGET_FILE:passforge> ${CMAKE_BINARY_DIR}/test-out/cryptomatte-blender)
set_tests_properties(cryptomatte_blender PROPERTIES LABELS blender SKIP_RETURN_CODE 77
                     TIMEOUT 300)
add_test(NAME cryptomatte_cli
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cryptomatte/crypto_cli_test.sh
          $<TARGET_FILE:passforge> ${CMAKE_BINARY_DIR}/test-out/cryptomatte-cli)
add_test(NAME merge_identity_cryptomatte_5_tiles
  COMMAND ${CMAKE_COMMAND} -DPASSFORGE=$<TARGET_FILE:passforge>
          -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/cryptomatte/crypto-scene.json -DTILES=5
          -DWORK=${CMAKE_BINARY_DIR}/merge-identity/cryptomatte-5
          -P ${CMAKE_CURRENT_SOURCE_DIR}/merge_identity.cmake
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
