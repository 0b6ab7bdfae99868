// The fast OBJ reader against tinyobjloader: on every file it accepts, the two must give
// the same positions, uvs and normals to the bit, the same triangles and materials; and it
// must decline what it does not read exactly.
#include "scene/obj_fast_reader.h"

#include <fmt/core.h>
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "scene/obj_loader.h"
#include "support/temp_dir.h"

namespace pf {
namespace {

namespace fs = std::filesystem;

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

template <typename T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

// Both readers on `text` (materials beside `dir`): the fast one must accept it, and its mesh
// must be the tinyobjloader reader's to the bit.
void expectAgreement(const std::string& text, const fs::path& dir, const std::string& label) {
  const std::string path = (dir / "agreement.obj").string();
  const TriangleMesh expected = loadObjWithTinyobjloader(text, path);
  const std::optional<TriangleMesh> fast = readObjFast(text, dir, SourceLocation{path, "", 0, 0});
  ASSERT_TRUE(fast.has_value()) << label << ": declined";
  EXPECT_TRUE(sameBits(fast->positions, expected.positions)) << label;
  EXPECT_TRUE(sameBits(fast->uvs, expected.uvs)) << label;
  EXPECT_TRUE(sameBits(fast->normals, expected.normals)) << label;
  EXPECT_EQ(fast->attributesPerVertex, expected.attributesPerVertex) << label;
  ASSERT_EQ(fast->indices.size(), expected.indices.size()) << label;
  for (size_t i = 0; i < expected.indices.size(); ++i)
    ASSERT_EQ(fast->indices[i], expected.indices[i]) << label << ": corner " << i;
  EXPECT_EQ(fast->materialSlots, expected.materialSlots) << label;
  ASSERT_EQ(fast->materials.size(), expected.materials.size()) << label;
  for (size_t i = 0; i < expected.materials.size(); ++i) {
    const auto& a = std::get<ObjMaterial>(fast->materials[i]);
    const auto& b = std::get<ObjMaterial>(expected.materials[i]);
    EXPECT_EQ(a.name, b.name) << label;
    EXPECT_EQ(a.diffuse.r, b.diffuse.r) << label;
    EXPECT_EQ(a.exponent, b.exponent) << label;
  }
}

// The fast reader's mesh of `text`, once expectAgreement has compared it with the other's.
std::optional<TriangleMesh> agreedMesh(const std::string& text, const std::string& label) {
  expectAgreement(text, ".", label);
  return readObjFast(text, ".", SourceLocation{label, "", 0, 0});
}

bool declines(const std::string& text) {
  return !readObjFast(text, ".", SourceLocation{"test.obj", "", 0, 0}).has_value();
}

TEST(ObjFastReader, AgreesWithTinyobjloaderOnTheSharedScenes) {
  int files = 0;
  for (const char* name :
       {"bunny/bunny.obj", "cornell/CornellBox-Original.obj", "cornell/CornellBox-Glossy.obj"}) {
    const fs::path path = fs::path(PASSFORGE_SHARED_DIR) / "scenes" / name;
    expectAgreement(readFile(path), path.parent_path(), path.string());
    ++files;
  }
  EXPECT_EQ(files, 3);
}

TEST(ObjFastReader, AgreesOnQuadsSplitAlongEitherDiagonal) {
  // The first quad's 0-2 diagonal is the shorter, the second's 1-3.
  expectAgreement(
      "v 0 0 0\nv 1 0 0\nv 1.2 1 0\nv 0 1 0\n"
      "v 0 0 1\nv 1 0 1\nv 1 1 1\nv -0.3 1.1 1\n"
      "f 1 2 3 4\nf 5 6 7 8\nf 1 2 3\n",
      ".", "quads");
}

TEST(ObjFastReader, AgreesOnEveryCornerFormAndLineEnd) {
  expectAgreement(
      "# comment\r\nv 0 0 0\r\nv 1 0 0\rv 0 1 0\n\tv  1   1 0 0.5 0.5 0.5\n"
      "vt 0 0\nvt 1 0 0\nvt 0 1\nvn 0 0 1\nvn 0 0 -1\n"
      "o first\ng a b\ns 1\nf 1 2 3\nf 1/1 2/2 3/3\ns off\n"
      "f 1//1 2//2 3//1  \nf 1/1/1 2/2/2 3/3/2 4/1/1\nvp 1 2\ncurv2 1 2\n"
      "f 0001/1/1 2/2/1 3/3/1\n",
      ".", "forms");
}

// `f i/i/i` everywhere, as many vt and vn as v: one normal and uv per vertex. One corner
// naming another normal makes them per corner again.
TEST(ObjFastReader, KeepsNormalsAndUvsPerVertexWhereEveryCornerNamesItsOwn) {
  const std::string shared =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvt 1 1\n"
      "vn 0 0 1\nvn 0 0.6 0.8\nvn 0.6 0 0.8\nvn 0 0 1\nf 1/1/1 2/2/2 3/3/3\n"
      "f 2/2/2 4/4/4 3/3/3\n";
  const std::optional<TriangleMesh> perVertex = agreedMesh(shared, "per vertex");
  ASSERT_TRUE(perVertex.has_value());
  EXPECT_TRUE(perVertex->attributesPerVertex);
  ASSERT_EQ(perVertex->normals.size(), 4u);
  ASSERT_EQ(perVertex->uvs.size(), 4u);
  EXPECT_EQ(perVertex->normals[perVertex->attributeIndex(1, 0)].y, 0.6f);  // vertex 2's
  EXPECT_EQ(perVertex->normals[perVertex->attributeIndex(0, 2)].x, 0.6f);  // vertex 3's
  EXPECT_EQ(perVertex->uvs[perVertex->attributeIndex(1, 1)].x, 1.f);       // vertex 4's uv

  const std::string mixed = shared + "f 1/1/2 2/2/2 3/3/3\n";
  const std::optional<TriangleMesh> perCorner = agreedMesh(mixed, "per corner");
  ASSERT_TRUE(perCorner.has_value());
  EXPECT_FALSE(perCorner->attributesPerVertex);
  EXPECT_EQ(perCorner->normals.size(), 9u);
  EXPECT_EQ(perCorner->normals[6].y, 0.6f);
  expectAgreement(shared + "vn 1 0 0\n", ".", "a normal more than positions");
}

TEST(ObjFastReader, AgreesOnMaterialsAcrossChunksAndLibraries) {
  test::TempDir dir("pf-objfast-");
  std::ofstream(dir.file("a.mtl")) << "newmtl red\nKd 1 0 0\nnewmtl green\nKd 0 1 0\n";
  std::ofstream(dir.file("b.mtl")) << "newmtl blue\nKd 0 0 1\n";
  std::string text = "usemtl red\nmtllib missing.mtl a.mtl b.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n";
  // Enough faces that the chunks change hands between the statements (1 MiB per chunk).
  const char* names[] = {"red", "green", "unknown", "blue", "usemtl"};
  for (int block = 0; block < 12; ++block) {
    if (block == 6) text += "mtllib b.mtl\nmtllib a.mtl\n";  // blue from here on
    text += std::string("usemtl ") + names[block % 5] + (block == 7 ? "" : " trailing") + "\n";
    for (int f = 0; f < 30000; ++f) text += "f 1 2 3\n";
  }
  text += "usemtl\nf 3 2 1\n";
  ASSERT_GT(text.size(), size_t(2) << 20);
  expectAgreement(text, dir.path(), "materials");
}

TEST(ObjFastReader, AgreesOnRelativeIndicesAcrossChunks) {
  // A quad of relative indices per block, some reaching back into the chunk before.
  std::string text = "vt 0 0\nvt 1 0\nvn 0 0 1\n";
  for (int block = 0; block < 40000; ++block) {
    const float x = float(block % 97), y = float(block % 89) * 0.5f;
    text += fmt::format("v {} {} 0\nv {} {} 0\nv {} {} 1\nv {} {} 1\n", x, y, x + 1, y, x + 1.5,
                        y + 1, x, y + 1);
    text += block % 3 || block == 0 ? "f -4/1/1 -3/2/1 -2/-1/-1 -1/1/1\n"
                                    : "f -8 -3 -2\nf 1/-2 -3/2 4\n";
  }
  ASSERT_GT(text.size(), size_t(2) << 20);
  expectAgreement(text, ".", "relative");
}

// Numbers of many shapes: long decimals (past tinyobjloader's table of powers), exponents,
// signs, leading zeros, integers. Compared to the bit.
TEST(ObjFastReader, ReadsNumbersToTheBitAsTinyobjloader) {
  std::mt19937 random(7);
  std::uniform_int_distribution<int> digit(0, 9), length(1, 12), exponent(-40, 40), form(0, 5);
  std::string text;
  for (int i = 0; i < 30000; ++i) {
    text += "v";
    for (int k = 0; k < 3; ++k) {
      std::string n = form(random) == 0 ? "-" : (form(random) == 0 ? "+" : "");
      for (int d = length(random); d > 0; --d) n += char('0' + digit(random));
      if (form(random) != 0) {
        n += ".";
        for (int d = length(random); d > 0; --d) n += char('0' + digit(random));
      }
      if (form(random) == 0) n += (form(random) < 3 ? "e" : "E") + std::to_string(exponent(random));
      text += " " + n;
    }
    text += "\n";
  }
  text += "f 1 2 3\n";
  expectAgreement(text, ".", "numbers");
}

TEST(ObjFastReader, DeclinesWhatItDoesNotReadExactly) {
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 2 2 0\n";
  EXPECT_FALSE(declines(tri + "f 1 2 3\n"));
  for (const char* line : {"f 1 2 3 4 5",
                           "f -6 -2 -3",
                           "f 0 1 2",
                           "f 1 2",
                           "f 1/ 2 3",
                           "f 1//2/ 2 3",
                           "f 1 2 3x",
                           "f +1 2 3",
                           "f 1 2 3 # comment",
                           "f 1 2 1234567890",
                           "f 1 2 6",
                           "vn 0 0 1\nf -3//1 -2//1 -1//2",
                           "l 1 2",
                           "p 1",
                           "t crease 1/0/0",
                           "vw 0 0 0.5",
                           "v .5 0 0",
                           "v 1e 0 0",
                           "v 1 0",
                           "v 1 2 nan",
                           "vt 0.5",
                           "vn 0 0 1e99999"}) {
    EXPECT_TRUE(declines(tri + line + "\n")) << line;
  }
  EXPECT_TRUE(declines(tri + "f 1 2 3\n" + std::string(1, '\0') + "\n"));
  EXPECT_TRUE(declines(""));                   // empty: the other reader reports it
  EXPECT_TRUE(declines(tri + "g nothing\n"));  // no faces
  // A face may name only what the lines above it declared.
  EXPECT_TRUE(declines("v 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0\n"));
}

// Random edits of a small OBJ, in OBJ's own alphabet: whatever the fast reader accepts,
// it must read as tinyobjloader does (the edits reach the edges of what it accepts).
TEST(ObjFastReader, AgreesOnRandomEditsWheneverItAccepts) {
  const std::string seed =
      "mtllib a.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 -1.5e-1\nvt 0 0\nvt 1 1\n"
      "vn 0 0 1\nusemtl red\nf 1/1/1 2/2/1 3/1/1\nf -4 -3 -2 -1\ng x\nf 1//1 3//1 4//1\n";
  test::TempDir dir("pf-objfast-");
  std::ofstream(dir.file("a.mtl")) << "newmtl red\nKd 1 0 0\n";
  const std::string alphabet = "0123456789 /-+.eE\nvtnf#\r\tgousemtl";
  std::mt19937 random(11);
  int accepted = 0;
  for (int round = 0; round < 20000; ++round) {
    std::string text = seed;
    for (int edit = 1 + round % 4; edit > 0; --edit) {
      const size_t at = random() % (text.size() + 1);
      const char c = alphabet[random() % alphabet.size()];
      switch (random() % 3) {
        case 0:
          text.insert(at, 1, c);
          break;
        case 1:
          if (at < text.size()) text.erase(at, 1);
          break;
        default:
          if (at < text.size()) text[at] = c;
          break;
      }
    }
    const SourceLocation where{"edit.obj", "", 0, 0};
    std::optional<TriangleMesh> fast;
    try {
      fast = readObjFast(text, dir.path(), where);
    } catch (const InputError&) {
      continue;  // a material library error: the same for both (the corpus test compares)
    }
    if (!fast) continue;
    ++accepted;
    expectAgreement(text, dir.path(), "edit " + std::to_string(round) + ": " + text);
    if (HasFailure()) break;
  }
  RecordProperty("accepted", accepted);
  EXPECT_GT(accepted, 2000);  // 3,125 of the 20,000 edited files when this was written
}

// Every fuzz seed and crash reproducer: what the fast reader accepts, it reads as
// tinyobjloader does, errors included.
TEST(ObjFastReader, AgreesOnTheFuzzCorpus) {
  const fs::path corpus = fs::path(PASSFORGE_SOURCE_DIR) / "fuzz/corpus/obj";
  int accepted = 0, declined = 0;
  for (const auto& entry : fs::directory_iterator(corpus)) {
    const std::string text = readFile(entry.path());
    const std::string path = (corpus / "agreement.obj").string();
    std::string fastError, tinyError;
    std::optional<TriangleMesh> fast;
    try {
      fast = readObjFast(text, corpus, SourceLocation{path, "", 0, 0});
    } catch (const InputError& e) {
      fastError = e.what();
    }
    try {
      loadObjWithTinyobjloader(text, path);
    } catch (const InputError& e) {
      tinyError = e.what();
    }
    if (!fast && fastError.empty()) {
      ++declined;
      continue;
    }
    ++accepted;
    EXPECT_EQ(fastError, tinyError) << entry.path();
    if (fast) expectAgreement(text, corpus, entry.path().string());
  }
  // 13 of the 253 seeds and reproducers when this was written; most are hostile on purpose.
  EXPECT_GE(accepted, 10);
  RecordProperty("accepted", accepted);
  RecordProperty("declined", declined);
}

}  // namespace
}  // namespace pf
