# diff: the pass-wise diff: layer matching, metrics, thresholds, reports (docs/diff.md).
pf_add_room(diff ROOMS passes io core LIBS TBB::tbb fmt::fmt nlohmann_json::nlohmann_json SOURCES
  thresholds.cpp
  metrics.cpp
  verdict.cpp
  layer_match.cpp
  metadata_diff.cpp
  recombination.cpp
  thumbnail.cpp
  strip_pair_reader.cpp
  file_layout.cpp
  layer_job.cpp
  cryptomatte_diff.cpp
  cryptomatte_job.cpp
  recombination_job.cpp
  diff_strips.cpp
  diff_engine.cpp
  json_report.cpp
  text_report.cpp
  html_report.cpp
  reference_update.cpp
  diff_command_run.cpp
)

# Same max error and verdict as OpenImageIO's idiff, when it is installed.
find_program(IDIFF_EXECUTABLE idiff)
set(pf_diff_idiff_test "")
if(IDIFF_EXECUTABLE)
  set(pf_diff_idiff_test idiff_crosscheck_test.cpp)
endif()
# diff_cli_test.cpp runs the built binary (the passforge target is defined in src/cmd).
pf_add_test(diff_test LINKS pf_diff SOURCES
  metrics_test.cpp
  thresholds_test.cpp
  diff_engine_test.cpp
  strip_pair_reader_test.cpp
  diff_foreign_test.cpp
  diff_cli_test.cpp
  ${pf_diff_idiff_test}
)
if(TARGET diff_test)
  target_compile_definitions(diff_test PRIVATE PASSFORGE_EXE="$<TARGET_FILE:passforge>")
  if(IDIFF_EXECUTABLE)
    target_compile_definitions(diff_test PRIVATE PASSFORGE_IDIFF="${IDIFF_EXECUTABLE}")
  endif()
  add_dependencies(diff_test passforge)
endif()
