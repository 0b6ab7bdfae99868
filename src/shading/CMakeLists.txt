# shading: the shader seam (parameter tables, inputs, the shading context, terms).
pf_add_room(shading ROOMS io core SOURCES
  param.cpp
  shader.cpp
  shader_docs.cpp
  shading_context.cpp
)
