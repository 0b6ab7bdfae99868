// An enum's names written once, in a table that serves both directions:
// printing a value and reading one (with the list of valid names for errors).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace pf {

template <class E>
struct EnumName {
  E value;
  const char* name;
};

// The name of `value`, or `unknown` when the table lacks it.
template <class E, size_t N>
const char* nameOf(const EnumName<E> (&names)[N], E value, const char* unknown = "?") {
  for (const EnumName<E>& n : names)
    if (n.value == value) return n.name;
  return unknown;
}

template <class E, size_t N>
std::optional<E> valueNamed(const EnumName<E> (&names)[N], std::string_view name) {
  for (const EnumName<E>& n : names)
    if (name == n.name) return n.value;
  return std::nullopt;
}

// Every name in table order, for choices and error messages.
template <class E, size_t N>
std::vector<std::string> allNames(const EnumName<E> (&names)[N]) {
  std::vector<std::string> out;
  for (const EnumName<E>& n : names) out.emplace_back(n.name);
  return out;
}

// Every value in table order.
template <class E, size_t N>
std::vector<E> allValues(const EnumName<E> (&names)[N]) {
  std::vector<E> out;
  for (const EnumName<E>& n : names) out.push_back(n.value);
  return out;
}

}  // namespace pf
