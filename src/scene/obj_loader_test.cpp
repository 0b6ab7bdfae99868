// Tests of the OBJ loader against hostile files: indices outside what the file declares,
// material libraries that are devices, and OBJ paths that are not regular files.
#include "scene/obj_loader.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>

#include "core/error.h"
#include "support/temp_dir.h"

namespace pf {
namespace {

std::string write(const test::TempDir& dir, const std::string& name, const std::string& text) {
  const std::string path = dir.file(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// The message of the InputError that loading `text` as an OBJ throws, or "" when it loads.
std::string loadError(const std::string& text) {
  test::TempDir dir("pf-obj-");
  try {
    loadObj(write(dir, "bad.obj", text));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* const kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

TEST(ObjLoader, LoadsATriangleWithNormalsAndUvs) {
  test::TempDir dir("pf-obj-");
  const TriangleMesh mesh =
      loadObj(write(dir, "ok.obj", std::string(kTriangle) + "vn 0 0 1\nvt 0 0\nvt 1 0\nvt 0 1\n" +
                                        "f 1/1/1 2/2/1 3/3/1\n"));
  ASSERT_EQ(mesh.indices.size(), 3u);
  ASSERT_EQ(mesh.normals.size(), 3u);
  EXPECT_EQ(mesh.normals[2].z, 1.f);
  ASSERT_EQ(mesh.uvs.size(), 3u);
  EXPECT_EQ(mesh.uvs[2].y, 1.f);
}

TEST(ObjLoader, AUvIndexPastTheDeclaredUvsIsAnErrorNotACrash) {
  EXPECT_NE(loadError(std::string(kTriangle) + "vt 0 0\nf 1/1 2/1 3/99999999\n")
                .find("face 1 refers to uv 99999999 of 1"),
            std::string::npos);
}

TEST(ObjLoader, AnOffByOneNormalIndexIsAnError) {
  EXPECT_NE(loadError(std::string(kTriangle) + "vn 0 0 1\nf 1//1 2//1 3//2\n")
                .find("face 1 refers to normal 2 of 1"),
            std::string::npos);
}

TEST(ObjLoader, AHugeUvIndexDoesNotOverflow) {
  const std::string error =
      loadError(std::string(kTriangle) + "vt 0 0\nf 1/1 2/1 3/2147483647\n");
  EXPECT_NE(error.find("refers to uv"), std::string::npos) << error;
}

TEST(ObjLoader, TheFaceNumberCountsAcrossShapes) {
  EXPECT_NE(loadError(std::string(kTriangle) + "vn 0 0 1\no a\nf 1//1 2//1 3//1\no b\n" +
                      "f 1//1 2//1 3//7\n")
                .find("face 2 refers to normal 7 of 1"),
            std::string::npos);
}

TEST(ObjLoader, AMaterialLibraryThatIsADeviceIsRefused) {
  const std::string error =
      loadError("mtllib /dev/zero\n" + std::string(kTriangle) + "f 1 2 3\n");
  EXPECT_NE(error.find("material library '/dev/zero': not a regular file"), std::string::npos)
      << error;
}

TEST(ObjLoader, AnObjThatIsNotARegularFileIsRefused) {
  test::TempDir dir("pf-obj-");
  const std::string fifo = dir.file("pipe.obj");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  try {
    loadObj(fifo);
    FAIL() << "a FIFO loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot read OBJ file: not a regular file"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(loadObj("/dev/zero"), InputError);
}

}  // namespace
}  // namespace pf
