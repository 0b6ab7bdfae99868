# The bad-input corpora (docs/reliability.md): one test per input kind, each running a few
# hundred damaged inputs through the real command line in forked children.
add_executable(bad_input_corpus bad_input_corpus.cpp passforge_main.cpp)
target_link_libraries(bad_input_corpus PRIVATE pf_commands)
pf_sanitized_test_options(bad_input_corpus)
target_include_directories(bad_input_corpus PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_compile_definitions(bad_input_corpus PRIVATE PASSFORGE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
foreach(kind exr exr-diff obj scene recipe thresholds gltf)
  add_test(NAME bad_input_${kind} COMMAND bad_input_corpus ${kind}
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(bad_input_${kind} PROPERTIES LABELS bad-input TIMEOUT 1200)
endforeach()

# Found by fuzz_recipe and fuzz_scene: nlohmann stops at a NUL byte, and the located JSON
# reader then looped forever on a lone '/' after it. The render must end, with exit 2 for
# the unknown section before the NUL.
add_test(NAME bad_input_json_nul_then_slash_ends
  COMMAND sh -c "rm -f \"$2.exr\" && printf '{\"nope\": 1}\\000 / x' > \"$2\" && \"$1\" render \"$2\" -o \"$2.exr\"; code=$?; test $code -eq 2 && test ! -e \"$2.exr\" || echo WRONG-EXIT-OR-FILE $code"
          sh $<TARGET_FILE:passforge> ${CMAKE_BINARY_DIR}/bad-input-nul.json)
set_tests_properties(bad_input_json_nul_then_slash_ends PROPERTIES TIMEOUT 60
  PASS_REGULAR_EXPRESSION "passforge: error: " FAIL_REGULAR_EXPRESSION "WRONG-EXIT-OR-FILE")

# Text after a NUL byte used to be ignored (`{}\0garbage` rendered the default scene).
add_test(NAME bad_input_json_text_after_nul_is_refused
  COMMAND sh -c "rm -f \"$2.exr\" && printf '{}\\000garbage' > \"$2\" && \"$1\" render \"$2\" -o \"$2.exr\" 2>&1; code=$?; test $code -eq 2 && test ! -e \"$2.exr\" || echo WRONG-EXIT-OR-FILE $code"
          sh $<TARGET_FILE:passforge> ${CMAKE_BINARY_DIR}/bad-input-nul-garbage.json)
set_tests_properties(bad_input_json_text_after_nul_is_refused PROPERTIES TIMEOUT 60
  PASS_REGULAR_EXPRESSION "bad-input-nul-garbage.json:1:3: .*a NUL byte in the text"
  FAIL_REGULAR_EXPRESSION "WRONG-EXIT-OR-FILE")
