// docs/shaders.md repeats each shader's parameter rows for reading; they must
// equal the tables (name, order, type, default) of every built-in shader, whose
// defaults must also satisfy their own choices and ranges.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "scene/scene_desc.h"
#include "shaders/registry.h"
#include "shading/shader.h"

namespace pf {
namespace {

struct DocRow {
  std::string name, type, defaultValue;
};

std::string stripTicks(std::string s) {
  if (s.size() >= 2 && s.front() == '`' && s.back() == '`') s = s.substr(1, s.size() - 2);
  return s;
}

// "### `shader`" headings and the "| `param` | type | `default` | ... |" rows below them.
std::map<std::string, std::vector<DocRow>> docRows(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::map<std::string, std::vector<DocRow>> rows;
  std::string line, shader;
  while (std::getline(in, line)) {
    if (line.rfind("#", 0) == 0) {
      shader = line.rfind("### `", 0) == 0 ? stripTicks(line.substr(4)) : "";
      if (!shader.empty()) rows[shader];
      continue;
    }
    if (shader.empty() || line.rfind("| `", 0) != 0) continue;
    std::vector<std::string> cells;
    size_t start = 2;
    for (int i = 0; i < 3; ++i) {
      size_t end = line.find(" | ", start);
      if (end == std::string::npos) break;
      cells.push_back(line.substr(start, end - start));
      start = end + 3;
    }
    if (cells.size() == 3)
      rows[shader].push_back({stripTicks(cells[0]), cells[1], stripTicks(cells[2])});
  }
  return rows;
}

std::string defaultText(const ParamDecl& p) {
  const std::string d = p.defaultValue.describe();
  return d.empty() ? "\"\"" : d;
}

TEST(ShadersDoc, ParameterRowsEqualTheTables) {
  const auto rows = docRows(std::string(PASSFORGE_SOURCE_DIR) + "/docs/shaders.md");
  for (const ShaderType* type : builtinShaders().types()) {
    SCOPED_TRACE(type->name);
    auto it = rows.find(type->name);
    ASSERT_NE(it, rows.end()) << "docs/shaders.md has no section ### `" << type->name << "`";
    const std::vector<DocRow>& doc = it->second;
    ASSERT_EQ(doc.size(), type->params.size());
    for (size_t i = 0; i < doc.size(); ++i) {
      const ParamDecl& p = type->params[i];
      EXPECT_EQ(doc[i].name, p.name);
      EXPECT_EQ(doc[i].type, toString(p.type)) << p.name;
      EXPECT_EQ(doc[i].defaultValue, defaultText(p)) << p.name;
    }
  }
}

TEST(ShaderTables, DefaultsAreWithinTheirOwnChoicesAndRanges) {
  int constrained = 0;
  for (const ShaderType* type : builtinShaders().types())
    for (const ParamDecl& p : type->params) {
      EXPECT_EQ(paramValueError(p, p.defaultValue), "") << type->name << "." << p.name;
      if (!constraintText(p).empty()) ++constrained;
    }
  // passforge_environment.type, texture_lookup wrap/filter/projection,
  // mib_amb_occlusion samples/output_mode, mib_bent_normal_env coordinate_space/env_samples,
  // passforge_emitter intensity.
  EXPECT_EQ(constrained, 9);
  const ParamDecl* type = builtinShaders().find("passforge_environment")->findParam("type");
  EXPECT_EQ(type->choices, environmentTypes());
}

}  // namespace
}  // namespace pf
