# comp: recipes, image operations, the contact sheet. Reads the pass model's default recipe.
file(GLOB operation_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ops/*.cpp)
pf_add_room(comp ROOMS passes io core LIBS TBB::tbb fmt::fmt nlohmann_json::nlohmann_json SOURCES
  recipe_reader.cpp
  recipe_parse.cpp
  comp_operation.cpp
  # The operations (comp_operation.h), each beside its kernel; ops/operation_list.cpp names
  # them all. Globbed: a new operation is its file and its line in the list.
  ${operation_sources}
  operation_reference.cpp
  comp_program.cpp
  result_slots.cpp
  recipe_source.cpp
  comp_output.cpp
  comp_runner.cpp
  contact_sheet.cpp
)
pf_add_test(comp_test LINKS pf_comp SOURCES
  recipe_parse_test.cpp
  comp_program_test.cpp
  comp_runner_test.cpp
  contact_sheet_test.cpp
  comp_foreign_test.cpp
)
