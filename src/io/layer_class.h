// How a layer is classified from its name and channels: the one rule set the EXR reader,
// the contact sheet and the diff thumbnails share (docs/exr-layout.md, "Pass classes").
#pragma once

#include <string>
#include <vector>

#include "io/image_types.h"

namespace pf {

// The class of a layer in a file without passforge metadata, from the last dot-component
// of its name (Blender, Nuke and Arnold conventions): Combined/rgba/beauty, AO/occlusion/
// bent_normal, data words (depth, Z, N, P, uv, normal, motion, id, index, crypto...),
// else lighting.
PassClass guessPassClass(const std::string& layerName);

// "CryptoObject00", "CryptoMaterial12": `crypto...` ending in two digits (the last
// dot-component of a layer name), as Cryptomatte writers name the rank layers.
bool isCryptomatteRankLayerName(const std::string& name);

// What a layer holds, finer than its class where showing it depends on that.
enum class LayerContent {
  Color,        // beauty, lighting, light_group: scene-linear colour
  Utility,      // occlusion, bent normals
  Normal,       // data: unit vectors (N, Normal)
  Uv,           // data: texture coordinates
  Id,           // data: integer ids (instance_id, ObjectID, IndexOB, a lone `id` channel)
  Cryptomatte,  // data: a Cryptomatte rank layer (<Crypto...>NN with R,G,B,A: id, coverage x2)
  OtherData,    // data: depth, P, motion vectors...
};

// `channels` are the layer's short channel names ("R", "Z", "id").
LayerContent layerContent(const std::string& layerName, PassClass passClass,
                          const std::vector<std::string>& channels);

}  // namespace pf
