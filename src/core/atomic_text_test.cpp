// writeTextAtomically: the text lands whole, the missing folders are made, no temporary
// file stays, and a destination that cannot be written is named.
#include "core/atomic_text.h"

#include <gtest/gtest.h>

#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/temp_dir.h"

namespace pf {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(WriteTextAtomically, ReplacesTheDestinationAndLeavesNoTemporary) {
  const test::TempDir tmp("pf-atomic-text-");
  const fs::path file = tmp.path() / "report.json";
  writeTextAtomically(file.string(), "old\n");
  writeTextAtomically(file.string(), std::string("new\0text\n", 9));
  EXPECT_EQ(read(file), std::string("new\0text\n", 9));
  EXPECT_EQ(std::distance(fs::directory_iterator(tmp.path()), fs::directory_iterator()), 1);
}

TEST(WriteTextAtomically, CreatesTheMissingFolders) {
  const test::TempDir tmp("pf-atomic-text-folders-");
  const fs::path file = tmp.path() / "a" / "b" / "index.html";
  writeTextAtomically(file.string(), "<html>");
  EXPECT_EQ(read(file), "<html>");
}

TEST(WriteTextAtomically, AFolderThatCannotBeWrittenIsNamed) {
  const test::TempDir tmp("pf-atomic-text-blocked-");
  std::ofstream(tmp.path() / "file") << "in the way";
  const std::string path = (tmp.path() / "file" / "report.json").string();
  try {
    writeTextAtomically(path, "text");
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pf
