# shading: the shader seam (parameter tables, inputs, the shading context, terms).
pf_add_room(shading ROOMS io core LIBS fmt::fmt SOURCES
  light.cpp
  light_type.cpp
  param.cpp
  shader.cpp
  reference_docs.cpp
  shading_context.cpp
)
