# core: math, the deterministic sampler, errors with locations, the located JSON reader,
# checked input files, atomic outputs and their cleanup on SIGINT/SIGTERM.
# Links no other room.
pf_add_room(core LIBS Imath::Imath fmt::fmt nlohmann_json::nlohmann_json Threads::Threads SOURCES
  atomic_output.cpp
  atomic_text.cpp
  error.cpp
  exr_names.cpp
  input_file.cpp
  interrupt_cleanup.cpp
  json_object_reader.cpp
  json_source.cpp
  frame_pattern.cpp
  keyframe_curve.cpp
  limits.cpp
  printable_text.cpp
  progress.cpp
  sampler.cpp
  sampling.cpp
  thread_count.cpp
  utf8.cpp
)
# The batch warp's loops vectorize only when the compiler may evaluate both sides of a
# select and call sqrt without errno. Neither changes a value: no FP traps are enabled and
# errno is never read after a warp.
set_source_files_properties(sampling.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math;-fno-math-errno")
pf_add_test(core_test LINKS pf_core SOURCES sampler_test.cpp sampling_test.cpp json_source_test.cpp json_object_reader_test.cpp box2i_test.cpp exr_names_test.cpp
  keyframe_curve_test.cpp frame_pattern_test.cpp
  atomic_output_test.cpp atomic_text_test.cpp input_file_test.cpp interrupt_cleanup_test.cpp limits_test.cpp printable_text_test.cpp progress_test.cpp math_test.cpp
  polynomial_trig_test.cpp thread_count_test.cpp)
