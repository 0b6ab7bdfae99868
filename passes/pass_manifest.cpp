// Writing and strictly reading the `passforge/passes` attribute.
#include "passes/pass_manifest.h"

#include <fmt/core.h>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/json_source.h"

namespace pf {

const PassManifestEntry* PassManifest::find(const std::string& name) const {
  for (const PassManifestEntry& e : entries)
    if (e.name == name) return &e;
  return nullptr;
}

std::vector<std::string> PassManifest::lightingNames() const {
  std::vector<std::string> names;
  for (const PassManifestEntry& e : entries)
    if (e.passClass == PassClass::Lighting) names.push_back(e.name);
  return names;
}

std::string writePassManifest(const PassManifest& manifest) {
  // nlohmann::json (not ordered_json): keys sorted, as every file written so far has them.
  nlohmann::json passes = nlohmann::json::array();
  for (const PassManifestEntry& e : manifest.entries)
    passes.push_back({{"name", e.name},
                      {"class", toString(e.passClass)},
                      {"channels", e.channels},
                      {"type", toString(e.type)}});
  return passes.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

namespace {

[[noreturn]] void badEntry(size_t index, const nlohmann::json& entry, const std::string& why) {
  throw InputError(fmt::format("entry {} ({}) {}", index, jsonExcerpt(entry), why));
}

PassManifestEntry readEntry(size_t index, const nlohmann::json& p) {
  if (!p.is_object())
    badEntry(index, p, "is not {\"name\": ..., \"class\": ..., \"channels\": [...]}");
  PassManifestEntry e;
  const auto name = p.find("name");
  if (name == p.end() || !name->is_string()) badEntry(index, p, "has no string \"name\"");
  e.name = name->get<std::string>();
  const auto passClass = p.find("class");
  if (passClass == p.end() || !passClass->is_string())
    badEntry(index, p, "has no string \"class\"");
  try {
    e.passClass = passClassFromString(passClass->get<std::string>());
  } catch (const InputError& error) {
    badEntry(index, p, std::string("has an ") + error.what());
  }
  const auto channels = p.find("channels");
  if (channels == p.end() || !channels->is_array()) badEntry(index, p, "has no \"channels\" array");
  for (const nlohmann::json& c : *channels) {
    if (!c.is_string()) badEntry(index, p, "has a channel that is not a string");
    e.channels.push_back(c.get<std::string>());
  }
  if (const auto type = p.find("type"); type != p.end()) {
    if (*type == "half")
      e.type = PixelType::Half;
    else if (*type != "float")
      badEntry(index, p, "has a \"type\" that is neither \"half\" nor \"float\"");
  }
  return e;
}

}  // namespace

PassManifest readPassManifest(const std::string& text) {
  // Said in our words: a message must not carry nlohmann's "[json.exception...]" text.
  const nlohmann::json passes = nlohmann::json::parse(text, nullptr, false);
  if (passes.is_discarded()) throw InputError("it is not JSON");
  if (!passes.is_array()) throw InputError("it is not a JSON array of passes");
  PassManifest manifest;
  for (size_t i = 0; i < passes.size(); ++i) {
    PassManifestEntry e = readEntry(i, passes[i]);
    if (manifest.find(e.name)) badEntry(i, passes[i], "lists pass '" + e.name + "' again");
    manifest.entries.push_back(std::move(e));
  }
  return manifest;
}

}  // namespace pf
