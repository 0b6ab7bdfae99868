target_sources(passforge_lib PRIVATE
  image_types.cpp
  layer_class.cpp
  id_palette.cpp
  color_manager.cpp
  display_image.cpp
  preview_writer.cpp
  exr_writer.cpp
  exr_reader.cpp
  exr_core_scanlines.cpp
  exr_core_error.cpp
  zip_bytes.cpp
  exr_describe.cpp
  texture_cache.cpp
  exr_strip_writer.cpp
  exr_core_strip_sink.cpp
  exr_core_attributes.cpp
  attribute_value.cpp
)

pf_add_test(color_test color_test.cpp)
# The bundled OCIO config must pass OCIO's own checker (exit code, and no ERROR lines).
find_program(OCIOCHECK_EXECUTABLE ociocheck)
if(PASSFORGE_BUILD_TESTS AND OCIOCHECK_EXECUTABLE)
  add_test(NAME ociocheck_bundled_config
    COMMAND ${OCIOCHECK_EXECUTABLE} --iconfig ${CMAKE_SOURCE_DIR}/config/passforge.ocio)
  set_tests_properties(ociocheck_bundled_config PROPERTIES FAIL_REGULAR_EXPRESSION "ERROR")
endif()
install(FILES ${CMAKE_SOURCE_DIR}/config/passforge.ocio DESTINATION share/passforge/config)
pf_add_test(exr_io_test exr_writer_test.cpp exr_reader_test.cpp exr_describe_test.cpp
  layer_class_test.cpp id_palette_test.cpp)
if(TARGET exr_io_test)
  target_link_libraries(exr_io_test PRIVATE GTest::gmock)  # matchers (HasSubstr, ElementsAre)
endif()
pf_add_test(exr_strip_writer_test exr_strip_writer_test.cpp)
pf_add_test(zip_bytes_test zip_bytes_test.cpp)
pf_add_test(exr_core_scanlines_test exr_core_scanlines_test.cpp)
pf_add_test(exr_core_strip_sink_test exr_core_strip_sink_test.cpp)
