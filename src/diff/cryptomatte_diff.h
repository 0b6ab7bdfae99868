// Cryptomatte layers compared by name, not by float id: per pixel, each file's ranked
// (id, coverage) pairs become name -> coverage through its own manifest, and the coverages
// of every name are compared under the type's threshold (docs/diff.md, "Cryptomatte").
#pragma once

#include <map>
#include <string>
#include <vector>

#include "diff/diff_result.h"
#include "diff/metrics.h"
#include "io/cryptomatte.h"
#include "io/exr_reader.h"

namespace pf {

// One Cryptomatte type found in both files (by type name).
struct CryptomattePlan {
  std::string name;  // the type name, as reported and configured ("CryptoObject")
  CryptomatteType reference, actual;
  // R, G, B, A of each rank layer in NN order: ranks (R, G), (B, A), ...
  std::vector<const ChannelInfo*> referenceChannels, actualChannels;
  std::vector<std::string> layers;  // the rank layers' names in either file
};

// The types both files describe in their metadata and hold rank layers of. A rank layer
// whose type is only in one file stays an ordinary layer.
std::vector<CryptomattePlan> planCryptomatteComparisons(const ExrFile& reference,
                                                        const ExrFile& actual);

// Per-strip statistics of one type; merged in strip order.
class CryptomatteAccumulator {
 public:
  CryptomatteAccumulator(const CryptomattePlan& plan, const LayerThreshold& threshold);
  // The plan's channels of one strip, in plan order.
  void add(const StripChannels& reference, const StripChannels& actual, const StripGeometry& g);
  void merge(const CryptomatteAccumulator& other);
  // One channel result per name whose coverage differs somewhere ("sphere"), the worst
  // pixel, fail/warn pixel counts; then evaluateLayer() decides.
  void finish(LayerResult& layer) const;

 private:
  struct NameStats {
    double maxAbs = 0, sumAbs = 0, sumSquared = 0;
    int x = -1, y = -1;
    float ref = 0, act = 0;
    uint64_t overFail = 0, overWarn = 0;
  };
  const CryptomattePlan* plan_;
  LayerThreshold threshold_;
  std::map<std::string, NameStats> names_;
  uint64_t pixels_ = 0, failPixels_ = 0, warnPixels_ = 0;
  bool identical_ = true;
};

}  // namespace pf
