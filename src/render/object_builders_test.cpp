// The two halves of the object types agree: every type the parser reads has a builder of
// the same name, and no builder is left without a type.
#include "render/object_builders.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "scene/object_types.h"

namespace pf {
namespace {

TEST(ObjectTypes, EveryTypeHasABuilderAndEveryBuilderAType) {
  ASSERT_EQ(objectTypes().size(), objectBuilders().size());
  for (size_t i = 0; i < objectTypes().size(); ++i) {
    EXPECT_EQ(objectTypes()[i].name, objectBuilders()[i].name);
    EXPECT_NE(objectTypes()[i].read, nullptr);
    EXPECT_NE(objectBuilders()[i].build, nullptr);
  }
}

TEST(ObjectTypes, AnUnknownTypeFailsAtTheObject) {
  ObjectDesc o;
  o.type = "cube";
  o.where.file = "s.json";
  try {
    objectBuilderFor(o);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "s.json");
    EXPECT_NE(std::string(e.what()).find("unknown object type 'cube'"), std::string::npos);
  }
}

}  // namespace
}  // namespace pf
