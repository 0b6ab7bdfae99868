# The regression suite: each example scene is rendered into the build tree and compared
# with its committed reference by `passforge diff` with per-pass thresholds
# (thresholds.json). A failure prints the layer, the metric, the pixel and the values.
# Update the references after an intended change with scripts/update-references.sh
# (docs/diff.md, "Regression suite").

# pf_add_regression(SCENE [RENDER_ARGS...]): tests regression_<scene>_render (renders
# examples/<scene>.json) and regression_<scene> (diffs it against references/<scene>.exr).
function(pf_add_regression scene)
  set(out ${CMAKE_BINARY_DIR}/regression/${scene}.exr)
  add_test(NAME regression_${scene}_render
    COMMAND passforge render examples/${scene}.json ${ARGN} --preview none --quiet -o ${out}
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(regression_${scene}_render PROPERTIES FIXTURES_SETUP regression_${scene})
  add_test(NAME regression_${scene}
    COMMAND passforge diff ${CMAKE_CURRENT_SOURCE_DIR}/references/${scene}.exr ${out}
            --config ${CMAKE_CURRENT_SOURCE_DIR}/thresholds.json
            --json ${CMAKE_BINARY_DIR}/regression/${scene}-diff.json
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(regression_${scene} PROPERTIES FIXTURES_REQUIRED regression_${scene})
endfunction()

# Every scene of scenes.txt that exists in examples/ and has a reference.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/scenes.txt pf_regression_lines REGEX "^[^#]")
foreach(line ${pf_regression_lines})
  separate_arguments(words UNIX_COMMAND "${line}")
  list(POP_FRONT words scene)
  if(EXISTS ${CMAKE_SOURCE_DIR}/examples/${scene}.json AND
     EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/references/${scene}.exr)
    pf_add_regression(${scene} ${words})
  else()
    message(STATUS "regression: no example or reference for '${scene}', not tested")
  endif()
endforeach()
