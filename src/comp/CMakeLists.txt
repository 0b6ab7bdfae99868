# comp: recipes, image operations, the contact sheet. Reads the renderer's default recipe.
pf_add_room(comp ROOMS render io core SOURCES
  recipe_reader.cpp
  recipe_parse.cpp
  comp_operation.cpp
  # The operations (comp_operation.h), each beside its kernel; the list names them all.
  ops/operation_list.cpp
  ops/weighted_sum.cpp
  ops/arithmetic.cpp
  ops/ambient_occlusion.cpp
  ops/over.cpp
  ops/channel_copy.cpp
  operation_reference.cpp
  comp_program.cpp
  result_slots.cpp
  recipe_source.cpp
  comp_output.cpp
  comp_runner.cpp
  thumbnail.cpp
  contact_sheet.cpp
)
pf_add_test(comp_test LINKS pf_comp SOURCES
  recipe_parse_test.cpp
  comp_program_test.cpp
  comp_runner_test.cpp
  contact_sheet_test.cpp
  comp_foreign_test.cpp
  thumbnail_test.cpp
)
