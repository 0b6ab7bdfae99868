# io: EXR read/write, OCIO color management, the texture cache, display images.
pf_add_room(io ROOMS passes core
  LIBS OpenEXR::OpenEXR OpenEXR::OpenEXRCore Imath::Imath PkgConfig::OCIO passforge_oiio_util
       PkgConfig::DEFLATE TBB::tbb fmt::fmt nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS}
  SOURCES
  image_types.cpp
  layer_class.cpp
  id_palette.cpp
  chromaticities.cpp
  cryptomatte.cpp
  color_manager.cpp
  display_image.cpp
  strip_downsampler.cpp
  preview_writer.cpp
  exr_writer.cpp
  exr_reader.cpp
  exr_window_read.cpp
  exr_yc_file.cpp
  exr_complete.cpp
  exr_header_check.cpp
  exr_describe.cpp
  texture_cache.cpp
  exr_strip_writer.cpp
  attribute_value.cpp
  oiio_loader.cpp
  exr_core/exr_core_scanlines.cpp
  exr_core/exr_core_error.cpp
  exr_core/zip_bytes.cpp
  exr_core/exr_core_strip_sink.cpp
  exr_core/exr_core_attributes.cpp
  exr_core/exr_core_header.cpp
  exr_metadata_params.cpp
  exr_oiio_header.cpp
)
# Everything passforge asks of libOpenImageIO proper, in a module loaded on first use
# (io/oiio_module/oiio_library.h says why). It links nothing of passforge: only standard and
# OpenImageIO types cross into it, and (outside sanitizer builds, whose runtime the executable
# provides) the link fails on any symbol it would expect from the process.
add_library(passforge_oiio MODULE
  oiio_module/image_files.cpp
  oiio_module/textures.cpp
  oiio_module/text.cpp
  oiio_module/library.cpp
)
target_include_directories(passforge_oiio PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(passforge_oiio PRIVATE PkgConfig::OIIO)
set_target_properties(passforge_oiio PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
if(NOT PASSFORGE_SANITIZE)
  target_link_options(passforge_oiio PRIVATE -Wl,-z,defs)
endif()
# Whatever links pf_io gets the module built; the loader knows where the build put it.
add_dependencies(pf_io passforge_oiio)
set_source_files_properties(oiio_loader.cpp PROPERTIES
  COMPILE_DEFINITIONS PASSFORGE_OIIO_MODULE_PATH="$<TARGET_FILE:passforge_oiio>")

# The bundled OCIO config is found beside the sources when passforge is not installed.
set_source_files_properties(color_manager.cpp PROPERTIES
  COMPILE_DEFINITIONS PASSFORGE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

pf_add_test(io_test LINKS pf_io SOURCES
  chromaticities_test.cpp
  color_test.cpp
  exr_writer_test.cpp
  exr_compression_test.cpp
  exr_reader_test.cpp
  exr_foreign_read_test.cpp
  exr_reader_agreement_test.cpp
  exr_header_check_test.cpp
  exr_describe_test.cpp
  layer_class_test.cpp
  id_palette_test.cpp
  cryptomatte_test.cpp
  strip_downsampler_test.cpp
  exr_strip_writer_test.cpp
  exr_core/zip_bytes_test.cpp
  exr_core/exr_core_scanlines_test.cpp
  exr_core/exr_core_strip_sink_test.cpp
  exr_core/core_unpack_repro_test.cpp
  exr_core/exr_core_header_test.cpp
)

# The bundled OCIO config must pass OCIO's own checker (exit code, and no ERROR lines).
find_program(OCIOCHECK_EXECUTABLE ociocheck)
if(PASSFORGE_BUILD_TESTS AND OCIOCHECK_EXECUTABLE)
  add_test(NAME ociocheck_bundled_config
    COMMAND ${OCIOCHECK_EXECUTABLE} --iconfig ${CMAKE_SOURCE_DIR}/config/passforge.ocio)
  set_tests_properties(ociocheck_bundled_config PROPERTIES FAIL_REGULAR_EXPRESSION "ERROR")
endif()
install(FILES ${CMAKE_SOURCE_DIR}/config/passforge.ocio DESTINATION share/passforge/config)
