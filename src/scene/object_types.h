// The object types of the scene's "objects" section, one row each: its name, its keys and
// how it reads them into an ObjectDesc. The building half (ObjectDesc -> Geometry) is a row
// of the same name in render/object_builders.cpp; a test ties the two lists.
#pragma once

#include <string>
#include <vector>

#include "core/json_object_reader.h"
#include "scene/scene_desc.h"

namespace pf {

struct ObjectType {
  std::string name;
  std::vector<std::string> keys;  // besides "name" and "type"
  // Reads (and checks) this type's keys from `item` into `out`; relative files resolve
  // against `directory`.
  void (*read)(JsonObjectReader& item, const std::string& directory, ObjectDesc& out) = nullptr;
};

// Every object type, in the order messages list them.
const std::vector<ObjectType>& objectTypes();
const ObjectType* findObjectType(const std::string& name);
std::vector<std::string> objectTypeNames();

}  // namespace pf
