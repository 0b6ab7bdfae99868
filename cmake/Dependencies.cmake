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
pkg_check_modules(OCIO REQUIRED IMPORTED_TARGET OpenColorIO>=2.1)
# libdeflate inflates EXR ZIP chunks ~2.3x faster than zlib (src/io/exr_core_scanlines.cpp).
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)

add_library(passforge_deps INTERFACE)
add_library(passforge::deps ALIAS passforge_deps)
target_link_libraries(passforge_deps INTERFACE
  embree TBB::tbb OpenEXR::OpenEXR OpenEXR::OpenEXRCore Imath::Imath tinyobjloader::tinyobjloader TinyGLTF::TinyGLTF
  nlohmann_json::nlohmann_json CLI11::CLI11 fmt::fmt Threads::Threads
  PkgConfig::OIIO PkgConfig::OCIO PkgConfig::DEFLATE)
