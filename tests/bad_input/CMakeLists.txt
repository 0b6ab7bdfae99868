# The bad-input corpora (docs/reliability.md): one test per input kind, each running a few
# hundred damaged inputs through the real command line in forked children.
get_target_property(pf_cmd_sources passforge SOURCES)
list(FILTER pf_cmd_sources EXCLUDE REGEX "(^|/)main\\.cpp$")
list(TRANSFORM pf_cmd_sources PREPEND ${CMAKE_SOURCE_DIR}/src/cmd/)
add_executable(bad_input_corpus bad_input_corpus.cpp passforge_main.cpp ${pf_cmd_sources})
target_link_libraries(bad_input_corpus PRIVATE pf_passes pf_comp pf_diff)
target_include_directories(bad_input_corpus PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_compile_definitions(bad_input_corpus PRIVATE PASSFORGE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
foreach(kind exr exr-diff obj scene recipe thresholds)
  add_test(NAME bad_input_${kind} COMMAND bad_input_corpus ${kind}
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(bad_input_${kind} PROPERTIES LABELS bad-input TIMEOUT 1200)
endforeach()
