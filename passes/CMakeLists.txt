# passes: the pass model (terms, the pass registry and its groups, light-group naming, the
# Cryptomatte constants, the default recipe, the black-pass rule, the passforge/passes
# manifest). Below everything but core: io writes and reads the manifest with it.
pf_add_room(passes ROOMS core LIBS fmt::fmt nlohmann_json::nlohmann_json SOURCES
  pass_class.cpp
  pass_registry.cpp
  pass_layout.cpp
  pass_manifest.cpp
  default_recipe.cpp
  black_passes.cpp
)
pf_add_test(passes_test LINKS pf_io SOURCES
  terms_test.cpp
  pass_registry_test.cpp
  pass_manifest_test.cpp
  black_passes_test.cpp
)
