// Layer classification by name: the pass class guess and the finer content of data layers.
#include "io/layer_class.h"

#include <algorithm>
#include <cctype>
#include <set>

namespace pf {
namespace {

std::string lowerCase(const std::string& s) {
  std::string out;
  for (char c : s) out += char(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// The last dot-component: ViewLayer.Depth -> Depth.
std::string lastComponent(const std::string& layerName) {
  return layerName.substr(layerName.rfind('.') + 1);
}

// Splits "ObjectID", "instance_id", "IndexOB" into lower-case words.
std::vector<std::string> nameWords(const std::string& name) {
  std::vector<std::string> words;
  std::string word;
  for (size_t i = 0; i < name.size(); ++i) {
    unsigned char c = static_cast<unsigned char>(name[i]);
    bool camelBreak =
        i > 0 && std::isupper(c) && std::islower(static_cast<unsigned char>(name[i - 1]));
    if (!std::isalnum(c) || camelBreak) {
      if (!word.empty()) words.push_back(word);
      word.clear();
    }
    if (std::isalnum(c)) word += char(std::tolower(c));
  }
  if (!word.empty()) words.push_back(word);
  return words;
}

bool hasWord(const std::vector<std::string>& words, const std::set<std::string>& wanted) {
  return std::any_of(words.begin(), words.end(),
                     [&](const std::string& w) { return wanted.count(w) > 0; });
}

const std::set<std::string> kIdWords = {"id", "index"};
const std::set<std::string> kNormalWords = {"n", "normal", "normals"};
const std::set<std::string> kUvWords = {"uv"};

}  // namespace

bool isCryptomatteRankLayerName(const std::string& name) {
  const size_t n = name.size();
  return n > 8 && lowerCase(name.substr(0, 6)) == "crypto" &&
         std::isdigit(static_cast<unsigned char>(name[n - 2])) &&
         std::isdigit(static_cast<unsigned char>(name[n - 1]));
}

PassClass guessPassClass(const std::string& layerName) {
  const std::string last = lastComponent(layerName);
  const std::string lower = lowerCase(last);
  static const std::set<std::string> kUtility = {"ao", "occlusion", "reflection_occlusion",
                                                 "bent_normal", "bentnormal"};
  if (lower == "combined" || lower == "rgba" || lower == "beauty") return PassClass::Beauty;
  if (kUtility.count(lower)) return PassClass::Utility;
  if (lower.rfind("crypto", 0) == 0) return PassClass::Data;
  static const std::set<std::string> kOtherDataWords = {"depth",  "z",      "p",   "position",
                                                        "vector", "motion", "mist"};
  const std::vector<std::string> words = nameWords(last);
  if (hasWord(words, kOtherDataWords) || hasWord(words, kIdWords) || hasWord(words, kNormalWords) ||
      hasWord(words, kUvWords))
    return PassClass::Data;
  return PassClass::Lighting;
}

LayerContent layerContent(const std::string& layerName, PassClass passClass,
                          const std::vector<std::string>& channels) {
  switch (passClass) {
    case PassClass::Beauty:
    case PassClass::Lighting:
    case PassClass::LightGroup:
      return LayerContent::Color;
    case PassClass::Utility:
      return LayerContent::Utility;
    case PassClass::Data:
      break;
  }
  const std::string last = lastComponent(layerName);
  if (isCryptomatteRankLayerName(last) && channels == std::vector<std::string>{"R", "G", "B", "A"})
    return LayerContent::Cryptomatte;
  const std::vector<std::string> words = nameWords(last);
  const bool idChannel = channels.size() == 1 && lowerCase(channels[0]) == "id";
  if (idChannel || hasWord(words, kIdWords)) return LayerContent::Id;
  if (hasWord(words, kNormalWords)) return LayerContent::Normal;
  if (hasWord(words, kUvWords)) return LayerContent::Uv;
  return LayerContent::OtherData;
}

}  // namespace pf
