// The deterministic QMC pattern of the glossy shaders against independent
// random samples: at the same sample count, the glossy_reflection pass is
// closer (RMSE) to a 4096-sample reference. Measured when written (32x32,
// 16 samples): QMC RMSE 0.154, independent random 0.284 (printed by the test).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "shaders/testing/glossy_test_support.h"

namespace pf {
namespace {

using nlohmann::json;

// A glossy floor seen from above reflecting three emitting balls.
json floorScene(const std::string& glossyType, int samples) {
  json balls = json::array(), instances = json::array();
  instances.push_back({{"name", "floor"}, {"object", "floor"}, {"material", "floor"}});
  const float positions[3][2] = {{-0.6f, -0.4f}, {0.5f, 0.1f}, {-0.1f, 0.7f}};
  for (int i = 0; i < 3; ++i)
    instances.push_back({{"name", "ball" + std::to_string(i)},
                         {"object", "ball"},
                         {"material", "ball"},
                         {"transform", {{"translate", {positions[i][0], 1, positions[i][1]}}}}});
  return {
      {"options", {{"width", 32}, {"height", 32}, {"samples", 1}}},
      {"camera",
       {{"projection", "orthographic"},
        {"eye", {0, 0.5, 0}},
        {"target", {0, 0, 0}},
        {"up", {0, 0, -1}},
        {"ortho_height", 3}}},
      {"environment", {{"type", "constant"}, {"color", {0.1, 0.1, 0.1}}}},
      {"shaders",
       {{{"name", "ball"}, {"type", "test_emit_color"}, {"params", {{"color", {4, 4, 4}}}}},
        {{"name", "floor"},
         {"type", glossyType},
         {"params",
          {{"reflection_color", {1, 1, 1}},
           {"environment_color", {1, 1, 1}},
           {"reflection_base_weight", 1},
           {"reflection_edge_weight", 1},
           {"single_env_sample", false},
           {"samples", samples},
           {"u_spread", 0.3},
           {"v_spread", 0.3}}}}}},
      {"materials",
       {{{"name", "ball"}, {"surface", "ball"}}, {{"name", "floor"}, {"surface", "floor"}}}},
      {"objects",
       {{{"name", "floor"}, {"type", "quad"}, {"size", {50, 50}}},
        {{"name", "ball"}, {"type", "sphere"}, {"radius", 0.3}}}},
      {"instances", instances},
      {"outputs", {{"passes", {"beauty", "lighting"}}}},
  };
}

std::vector<float> glossyPass(const std::string& type, int samples) {
  RenderJobResult r = testing::renderTestScene(floorScene(type, samples).dump());
  return testing::layerNamed(r.image, "glossy_reflection").pixels;
}

double rmse(const std::vector<float>& a, const std::vector<float>& ref) {
  double sum = 0;
  for (size_t i = 0; i < a.size(); ++i) sum += (a[i] - ref[i]) * double(a[i] - ref[i]);
  return std::sqrt(sum / static_cast<double>(a.size()));
}

TEST(GlossyNoise, QmcHasLowerRmseThanIndependentSamplesAtTheSameCount) {
  const std::vector<float> reference = glossyPass("mib_glossy_reflection", 4096);
  const int samples = 16;
  const double qmc = rmse(glossyPass("mib_glossy_reflection", samples), reference);
  const double independent =
      rmse(glossyPass("test_glossy_reflection_independent", samples), reference);
  std::cout << "glossy_reflection RMSE vs 4096 samples at " << samples << " samples: QMC " << qmc
            << ", independent random " << independent << "\n";
  ::testing::Test::RecordProperty("rmse_qmc", std::to_string(qmc));
  ::testing::Test::RecordProperty("rmse_independent", std::to_string(independent));
  // The reference is not trivially flat: the balls' reflections are in it.
  double mean = 0;
  for (float v : reference) mean += v;
  EXPECT_GT(mean / reference.size(), 0.2);
  EXPECT_GT(independent, 0.0);
  EXPECT_LT(qmc, 0.8 * independent);
}

}  // namespace
}  // namespace pf
