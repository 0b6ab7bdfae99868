# comp: recipes, image operations, the contact sheet. Reads the renderer's default recipe.
pf_add_room(comp ROOMS render io core SOURCES
  recipe_parse.cpp
  operations.cpp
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
