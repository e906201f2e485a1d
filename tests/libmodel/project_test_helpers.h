#pragma once
// What the project-file tests share: the scenes they save, the poses their fixtures gave, the
// errors they expect.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "polyp/anim/evaluate.h"
#include "polyp/anim/motion/drawn.h"
#include "polyp/model/core/atomic_file.h"
#include "polyp/model/io/project_file.h"
#include "polyp/model/scenes/anemone.h"

namespace project_test {

using namespace polyp;

/// The scene poses at t (0.5 s unless said), secondary motion included, as it did when its fixture
/// was saved (tests/fixtures/<name>.pose_t<t>.json), every joint within 1e-12.
inline void expectPoseAsSaved(const anim::Scene& scene, const std::string& name,
                              const std::string& t = "0.5") {
  const auto expected = nlohmann::json::parse(
      model::readFile(std::string(POLYP_TEST_DATA) + "/../tests/fixtures/" + name + ".pose_t" + t + ".json"));
  const anim::ScenePose pose = anim::evaluate(scene, std::stod(t));
  std::size_t j = 0;
  for (const auto& part : expected["parts"]) {
    for (const auto& p : part["joints"]) {
      EXPECT_LT((pose.creatures[0].positions[j] - anim::Vec3(p[0], p[1], p[2])).norm(), 1e-12)
          << name << " " << j;
      ++j;
    }
  }
  EXPECT_EQ(j, pose.creatures[0].positions.size()) << name;
}

/// The index of part `part`'s first layer of that kind in a saved document (version 10 on).
inline std::size_t layerIndex(const nlohmann::json& doc, int part, const std::string& kind) {
  const auto& layers = doc["scene"]["creatures"][0]["parts"][part]["layers"];
  for (std::size_t i = 0; i < layers.size(); ++i)
    if (layers[i]["kind"] == kind) return i;
  ADD_FAILURE() << "no " << kind << " layer on part " << part;
  return 0;
}

inline anim::Scene animatedScene() {
  anim::Scene scene;
  scene.creatures.push_back(model::buildAnemone({.tentacles = 4}));
  anim::Part& t = scene.creatures[0].parts[2];
  anim::Stroke s;
  for (int k = 0; k <= 20; ++k)
    s.samples.push_back({0.1 + k * 0.021, anim::Vec3(k * 0.5, 20.0 - k * 0.1, 0.3 * k)});
  anim::StrokeProcessing processing;
  processing.loop = anim::LoopMode::PingPong;
  setOwnMotion(t, anim::makeMotion(t, 14, s, processing, 0.75));
  return scene;
}

inline std::string parseError(std::string_view bytes) {
  try {
    model::parseProject(bytes);
  } catch (const anim::Error& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace project_test
