# sources of src/comp are added by target_sources(passforge_lib PRIVATE ...)
target_sources(passforge_lib PRIVATE
  default_recipe.cpp
  recipe_parse.cpp
  operations.cpp
  comp_program.cpp
  recipe_source.cpp
  comp_output.cpp
  comp_runner.cpp
  thumbnail.cpp
  contact_sheet.cpp
)

pf_add_test(comp_recipe_test recipe_parse_test.cpp)
pf_add_test(comp_program_test comp_program_test.cpp)
pf_add_test(comp_runner_test comp_runner_test.cpp)
pf_add_test(comp_sheet_test contact_sheet_test.cpp)
pf_add_test(comp_thumbnail_test thumbnail_test.cpp)
