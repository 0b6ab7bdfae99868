# The commands, compiled once for the tool and for the bad-input harness
# (tests/bad_input), which runs passforge's main in forked children.
add_library(pf_commands OBJECT
  command.cpp
  command_table.cpp
  render_command.cpp
  merge_command.cpp
  farm_command.cpp
  bake_command.cpp
  info_command.cpp
  diff_command.cpp
  comp_command.cpp
  sheet_command.cpp
  reference_commands.cpp
  passes_command.cpp
)
target_include_directories(pf_commands PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(pf_commands PUBLIC pf_shaders pf_merge pf_comp pf_diff pf_farm CLI11::CLI11 TBB::tbb fmt::fmt)
add_executable(passforge main.cpp)
target_link_libraries(passforge PRIVATE pf_commands)

if(PASSFORGE_BUILD_TESTS)
  # docs/shader-reference.md is generated from the parameter tables; it must be current
  # (regenerate: passforge shaders --markdown > docs/shader-reference.md).
  add_test(NAME shader_reference_doc_is_current
    COMMAND sh -c "\"$1\" shaders --markdown | diff -u \"$2\" -" sh $<TARGET_FILE:passforge>
            ${CMAKE_SOURCE_DIR}/docs/shader-reference.md)
  # docs/light-reference.md is generated from the light type tables; it must be current
  # (regenerate: passforge lights --markdown > docs/light-reference.md).
  add_test(NAME light_reference_doc_is_current
    COMMAND sh -c "\"$1\" lights --markdown | diff -u \"$2\" -" sh $<TARGET_FILE:passforge>
            ${CMAKE_SOURCE_DIR}/docs/light-reference.md)
  # passforge lights NAME: one type with the common keys; an unknown name exits 2 with a suggestion.
  add_test(NAME passforge_lights_spot
    COMMAND passforge lights spot)
  set_tests_properties(passforge_lights_spot PROPERTIES
    PASS_REGULAR_EXPRESSION "penumbra +scalar >= 0 +default 0 .*every light also has:.*intensity")
  add_test(NAME passforge_lights_unknown_exits_2
    COMMAND sh -c "\"$1\" lights spto 2>&1; test $? -eq 2 || echo WRONG-EXIT" sh $<TARGET_FILE:passforge>)
  set_tests_properties(passforge_lights_unknown_exits_2 PROPERTIES
    PASS_REGULAR_EXPRESSION "unknown light type 'spto' \\(did you mean \"spot\"\\?\\)"
    FAIL_REGULAR_EXPRESSION "WRONG-EXIT")
  # The pass table in docs/passes.md (between its BEGIN/END markers) is generated from the
  # pass registry; it must be current (regenerate with passforge passes --markdown).
  add_test(NAME pass_table_doc_is_current
    COMMAND sh -c "sed -n '/^<!-- BEGIN passforge passes --markdown/,/^<!-- END/p' \"$2\" | sed -e 1d -e '$d' > \"$3\" && \"$1\" passes --markdown | diff -u \"$3\" -"
            sh $<TARGET_FILE:passforge> ${CMAKE_SOURCE_DIR}/docs/passes.md
            ${CMAKE_BINARY_DIR}/passes-doc-table.md)
  # The operations table in docs/compositing.md (between its BEGIN/END markers) is generated
  # from the operation rows; it must be current (regenerate with passforge operations --markdown).
  add_test(NAME operation_table_doc_is_current
    COMMAND sh -c "sed -n '/^<!-- BEGIN passforge operations --markdown/,/^<!-- END/p' \"$2\" | sed -e 1d -e '$d' > \"$3\" && \"$1\" operations --markdown | diff -u \"$3\" -"
            sh $<TARGET_FILE:passforge> ${CMAKE_SOURCE_DIR}/docs/compositing.md
            ${CMAKE_BINARY_DIR}/operations-doc-table.md)
  # passforge operations NAME: one operation's keys; an unknown name exits 2 with a suggestion.
  add_test(NAME passforge_operations_remix
    COMMAND passforge operations remix)
  set_tests_properties(passforge_operations_remix PROPERTIES
    PASS_REGULAR_EXPRESSION "remix: .*terms +\\(a list of")
  add_test(NAME passforge_operations_unknown_exits_2
    COMMAND sh -c "\"$1\" operations remx 2>&1; test $? -eq 2 || echo WRONG-EXIT" sh $<TARGET_FILE:passforge>)
  set_tests_properties(passforge_operations_unknown_exits_2 PROPERTIES
    PASS_REGULAR_EXPRESSION "unknown operation 'remx' \\(did you mean \"remix\"\\?\\)"
    FAIL_REGULAR_EXPRESSION "WRONG-EXIT")
  # passforge info: JSON for a shared EXR, and exit code 2 for a file that is not there.
  add_test(NAME passforge_info_json
    COMMAND passforge info --json ${PASSFORGE_SHARED_DIR}/envmaps/studio.exr)
  set_tests_properties(passforge_info_json PROPERTIES
    PASS_REGULAR_EXPRESSION "\"class\": \"beauty\",\n *\"name\": \"beauty\"")
  add_test(NAME passforge_info_missing_file_exits_2
    COMMAND sh -c "\"$1\" info no-such-file.exr; test $? -eq 2" sh $<TARGET_FILE:passforge>)
endif()

if(PASSFORGE_BUILD_TESTS)
  # passforge bake: the example's bake step at a small size, and exit code 2 for an unknown instance.
  add_test(NAME passforge_bake_example
    COMMAND passforge bake examples/bake-bent-normals.json --instance floor --shader floor_bent
            --resolution 24 --half -o ${CMAKE_BINARY_DIR}/bake-test-floor-bent.exr
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(passforge_bake_example PROPERTIES
    PASS_REGULAR_EXPRESSION "baked 'floor' with 'floor_bent': 24x24 texels, 576 on the surface")
  # The baked texture is raw data (class utility), not a beauty: info says so.
  add_test(NAME passforge_bake_texture_is_class_utility
    COMMAND sh -c "\"$1\" bake examples/bake-bent-normals.json --instance floor --resolution 8 -q -o \"$2\" && \"$1\" info \"$2\""
            sh $<TARGET_FILE:passforge> ${CMAKE_BINARY_DIR}/bake-test-class.exr
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(passforge_bake_texture_is_class_utility PROPERTIES
    PASS_REGULAR_EXPRESSION "beauty +utility +0 +R G B A \\(float\\)")
  add_test(NAME passforge_bake_unknown_instance_exits_2
    COMMAND sh -c "\"$1\" bake examples/bake-bent-normals.json --instance nope -o x.exr; test $? -eq 2"
            sh $<TARGET_FILE:passforge>
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endif()
