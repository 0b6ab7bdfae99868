// A recipe compiled against the layers of its files: what to read, and the steps that
// turn one strip of those channels into one strip of the result.
#pragma once

#include <string>
#include <vector>

#include "comp/channel_view.h"
#include "comp/recipe.h"
#include "comp/result_slots.h"

namespace pf {

// The layers a recipe may read. Implemented over ExrFiles by the runner, over in-memory
// images by tests. File "" is the input; other files are plates named in the recipe.
class LayerCatalog {
 public:
  virtual ~LayerCatalog() = default;
  // Short channel names of `layer` in `file`, or nullptr when the file has no such layer.
  virtual const std::vector<std::string>* findLayer(const std::string& file,
                                                    const std::string& layer) const = 0;
  // Every layer of `file` as "name (R,G,B)", for error messages.
  virtual std::vector<std::string> describeLayers(const std::string& file) const = 0;
  virtual std::string displayName(const std::string& file) const = 0;
};

// --gain PASS=...: one factor for every color channel, or one per color channel.
struct PassGain {
  std::string pass;
  std::vector<float> factors;
  std::string text;  // as given on the command line
};

// Parses "PASS=STOPS" (every color channel times 2^STOPS) or "PASS=R,G,B" (linear factors).
// InputError on anything else.
PassGain parsePassGain(const std::string& text);

struct ChannelRef {
  std::string layer;
  std::string channel;
};

// One layer read from one file: `channels` sit at [firstChannel, +size) of that file's strip.
struct SourceRead {
  int file = 0;
  std::string layer;       // name in the file
  std::string recipeName;  // name the recipe used
  std::vector<std::string> channels;
  int firstChannel = 0;
  std::vector<float> scale;  // per read channel, from --gain; empty = none
};

struct CompiledValue {
  enum class Kind { Source, Result, Constant };
  Kind kind = Kind::Constant;
  int index = -1;             // source or result index
  std::vector<int> channels;  // per channel of the value: index into the source/result/constant
  std::vector<float> constant;
};

struct CompiledStep {
  int result = -1;
  std::vector<CompiledValue> inputs;  // what the kernel reads, in its order
  StepKernel kernel;
};

struct CompProgram {
  std::vector<std::string> files;                     // [0] = "" (the input)
  std::vector<std::vector<ChannelRef>> fileChannels;  // what each file's strip holds, in order
  std::vector<SourceRead> sources;
  std::vector<std::string> resultNames;
  std::vector<std::vector<std::string>> resultChannels;
  std::vector<CompiledStep> steps;
  int output = -1;

  const std::vector<std::string>& outputChannels() const { return resultChannels[output]; }
};

// Resolves names (results of earlier steps, then the recipe's "layers" map, then the file's
// layers; the bare R,G,B,A channels are the layer "beauty"), checks channel counts and applies
// --gain to the layers read. InputError on any unknown layer, channel, result or mismatch, with the
// recipe's JSON path.
CompProgram compileRecipe(const Recipe& recipe, const LayerCatalog& catalog,
                          const std::vector<PassGain>& gains = {});

// Runs a program on strips; holds the intermediate buffers, so use one per thread. A result's
// buffer is reused once its last reader ran (result_slots.h).
class StripEvaluator {
 public:
  explicit StripEvaluator(const CompProgram& program)
      : program_(program), slots_(assignResultSlots(program)) {}
  // fileStrips[f]: n pixels of program.fileChannels[f] interleaved (gains are applied to it
  // in place). Returns n pixels of the output channels, valid until the next call.
  const float* run(const std::vector<float*>& fileStrips, size_t n);

 private:
  const CompProgram& program_;
  ResultSlots slots_;
  std::vector<std::vector<float>> buffers_;  // per slot
};

}  // namespace pf
