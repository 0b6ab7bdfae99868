# All dependencies come from Debian 12 packages; nothing is downloaded.
find_package(PkgConfig REQUIRED)
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(OpenEXR 3 REQUIRED)
find_package(Imath REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(TinyGLTF REQUIRED)  # libtinygltf-dev 2.7: glTF 2.0 scenes
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
# OIIO's CMake config points at /usr/include/opencv4 (only present with
# libopencv-dev) and OCIO's lives in /usr/share/cmake: pkg-config avoids both.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO>=2.4)
# passforge itself links only libOpenImageIO_Util (TypeDesc, ParamValue, ustring, Strutil,
# farmhash: 9 libraries). libOpenImageIO proper brings 258 more (FFmpeg, OpenCV, DCMTK, ...),
# ~0.2-0.6 s of dynamic loading per process: only the module src/io/oiio_module links it
# (PkgConfig::OIIO), loaded when needed (src/io/oiio_loader.h), and test code that calls it.
find_library(OIIO_UTIL_LIBRARY OpenImageIO_Util HINTS ${OIIO_LIBRARY_DIRS} REQUIRED)
add_library(passforge_oiio_util INTERFACE)
target_include_directories(passforge_oiio_util INTERFACE ${OIIO_INCLUDE_DIRS})
target_link_libraries(passforge_oiio_util INTERFACE ${OIIO_UTIL_LIBRARY})
pkg_check_modules(OCIO REQUIRED IMPORTED_TARGET OpenColorIO>=2.1)
# libdeflate inflates EXR ZIP chunks ~2.3x faster than zlib (src/io/exr_core_scanlines.cpp).
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)

# Each room names the libraries it uses itself (pf_add_room LIBS in its CMakeLists.txt).
