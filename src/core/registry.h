// A fixed list of named table rows (shader types, light types) and the lookup
// by name both the parser and the builders use.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace pf {

// The first of `items` whose `name` is `name`, or null.
template <class T>
const T* findByName(const std::vector<T>& items, std::string_view name) {
  for (const T& item : items)
    if (item.name == name) return &item;
  return nullptr;
}

// `T` has a `std::string name`; the registry only points at rows that live
// for the program (function-local statics).
template <class T>
class Registry {
 public:
  explicit Registry(std::vector<const T*> types) : types_(std::move(types)) {}
  const T* find(std::string_view name) const {
    for (const T* t : types_)
      if (t->name == name) return t;
    return nullptr;
  }
  const std::vector<const T*>& types() const { return types_; }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const T* t : types_) out.push_back(t->name);
    return out;
  }

 private:
  std::vector<const T*> types_;
};

}  // namespace pf
