target_sources(passforge_lib PRIVATE
  param.cpp
  shader.cpp
  shader_docs.cpp
  shading_context.cpp
)
