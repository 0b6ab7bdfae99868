# The pass-wise diff: layer matching, metrics, thresholds, reports (docs/diff.md).
target_sources(passforge_lib PRIVATE
  thresholds.cpp
  metrics.cpp
  verdict.cpp
  layer_match.cpp
  metadata_diff.cpp
  recombination.cpp
  thumbnail.cpp
  diff_engine.cpp
  atomic_text.cpp
  json_report.cpp
  text_report.cpp
  html_report.cpp
  reference_update.cpp
  diff_command_run.cpp
)

pf_add_test(diff_unit_test metrics_test.cpp thresholds_test.cpp)
pf_add_test(diff_engine_test diff_engine_test.cpp)

# The built binary's exit codes and messages (the passforge target is defined in src/cmd).
pf_add_test(diff_cli_test diff_cli_test.cpp)
if(TARGET diff_cli_test)
  target_compile_definitions(diff_cli_test PRIVATE PASSFORGE_EXE="$<TARGET_FILE:passforge>")
  add_dependencies(diff_cli_test passforge)
endif()

# Same max error and verdict as OpenImageIO's idiff, when it is installed.
find_program(IDIFF_EXECUTABLE idiff)
if(IDIFF_EXECUTABLE)
  pf_add_test(diff_idiff_test idiff_crosscheck_test.cpp)
  if(TARGET diff_idiff_test)
    target_compile_definitions(diff_idiff_test PRIVATE PASSFORGE_IDIFF="${IDIFF_EXECUTABLE}")
  endif()
endif()
