// Issue 29: a recorded log replays as the report's prototype played it. The references in
// tests/fixtures/prototype/ are the prototype's own replay of each shipped log (its unmodified
// code in headless Chromium, bench/prototype/run.sh, reduced by bench/prototype/reduce.py): every
// animated object's effector each 64 ms — in the world for an object on a still parent, relative
// to its own root for a detail on a moving parent. Polyp's replay must follow it within 1.5% of
// the object's height (world) and 3.5% (relative), its path spanning at least 80% of the
// prototype's — in phase, too (the issue asks phase-free: each timeline now starts where the
// prototype's does). A detail's tip, where its own velocity skinning shows, within 3.5% as well.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "polyp/anim/evaluate.h"
#include "polyp/model/core/atomic_file.h"
#include "polyp/model/io/project_file.h"
#include "polyp/model/scenes/stroke_log.h"

using namespace polyp;
using anim::Vec3;

namespace {

const char* const kLogs[] = {"Bend_Levels",     "Cycle_Pole",     "Default_Levels",
                             "Example2_Flower", "Example_Flower", "ParentVS2_Test2",
                             "ParentVS3_Test2", "ParentVS_Test2", "Performance_Anemone"};
const std::string kData = std::string(POLYP_TEST_DATA);
constexpr double kStep = 0.064;  // the references' step: every 4th frame of the prototype's clock

struct Reference {
  int object = 0, effector = 0;
  double height = 0.0;
  bool relative = false;  ///< effector relative to the object's root (a detail on a moving parent)
  std::vector<Vec3> path = {};
  std::vector<Vec3> tip = {};  ///< a detail's last joint relative to its root (its own velocity skinning)
};

struct Fit {
  double worst = 0.0;  ///< the largest distance from the prototype's path, over the height
  double span = 0.0;   ///< Polyp's path's extent over the prototype's
};

double extent(const std::vector<Vec3>& path) {
  Eigen::AlignedBox3d box;
  for (const auto& p : path) box.extend(p);
  return box.diagonal().norm();
}

/// Polyp's path of one joint of an object at the references' times, in the world or relative to
/// the object's root.
std::vector<Vec3> polypPath(const std::vector<anim::CreaturePose>& poses, const anim::Creature& c, int object,
                            int joint, bool relative) {
  const auto first = static_cast<std::size_t>(c.jointOffsets()[static_cast<std::size_t>(object)]);
  std::vector<Vec3> path;
  for (const auto& pose : poses) {
    const Vec3 e = pose.positions[first + static_cast<std::size_t>(joint)];
    path.push_back(relative ? Vec3(e - pose.positions[first]) : e);
  }
  return path;
}

/// How Polyp's path fits the reference, over the reference's samples from `from` on.
Fit fit(const std::vector<Vec3>& polyp, const std::vector<Vec3>& reference, double height,
        std::size_t from = 0) {
  Fit f;
  const std::vector<Vec3> compared(reference.begin() + static_cast<std::ptrdiff_t>(from), reference.end());
  const std::vector<Vec3> ours(polyp.begin() + static_cast<std::ptrdiff_t>(from), polyp.end());
  for (std::size_t k = 0; k < compared.size(); ++k)
    f.worst = std::max(f.worst, (ours[k] - compared[k]).norm() / height);
  f.span = extent(ours) / extent(compared);
  return f;
}

/// A part's tip relative to its root, every 128 ms from 2 s to 12 s.
std::vector<Vec3> tipPath(const anim::Scene& scene, int part) {
  const anim::Creature& c = scene.creatures.at(0);
  const auto first = static_cast<std::size_t>(c.jointOffsets()[static_cast<std::size_t>(part)]);
  const auto tip = first + static_cast<std::size_t>(c.parts[static_cast<std::size_t>(part)].jointCount() - 1);
  std::vector<Vec3> path;
  anim::CreaturePose pose;
  for (int k = 0; k < 79; ++k) {
    anim::evaluateCreature(c, 2.0 + k * 2.0 * kStep, pose, scene.secondary);
    path.push_back(pose.positions[tip] - pose.positions[first]);
  }
  return path;
}

/// How far own velocity skinning moves part i's tip, under `model` (RMS over the samples, world
/// units): the part's tip with its own velocity skinning against without, nothing else secondary.
double ownLag(anim::Scene scene, std::size_t i, anim::SecondaryModel model) {
  for (auto& q : scene.creatures[0].parts) {
    q.secondary.model = model;
    q.secondary.inducedGain = 0.0;
  }
  anim::Scene without = scene;
  without.creatures[0].parts[i].secondary.ownGain = 0.0;
  const std::vector<Vec3> a = tipPath(scene, static_cast<int>(i)), b = tipPath(without, static_cast<int>(i));
  double sum = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) sum += (a[k] - b[k]).squaredNorm();
  return std::sqrt(sum / static_cast<double>(a.size()));
}

}  // namespace

TEST(ReplayFidelity, EveryShippedLogPlaysAsThePrototypePlayedIt) {
  for (const char* name : kLogs) {
    const auto doc = nlohmann::json::parse(
        model::readFile(kData + "/../tests/fixtures/prototype/" + std::string(name) + ".json"));
    std::vector<Reference> references;
    std::size_t samples = 0;
    for (const auto& o : doc["objects"]) {
      Reference r{o["object"], o["effector"], o["height"], o["frame"] == "root", {}, {}};
      for (const auto& p : o["path"]) r.path.emplace_back(p[0], p[1], p[2]);
      if (o.contains("tip")) {
        for (const auto& p : o["tip"]) r.tip.emplace_back(p[0], p[1], p[2]);
      }
      samples = r.path.size();
      references.push_back(std::move(r));
    }
    const anim::Scene scene = model::replayStrokeLog(
        model::loadStrokeLog(kData + "/prototype/logs/" + std::string(name) + ".json"));
    const anim::Creature& c = scene.creatures.at(0);
    std::vector<anim::CreaturePose> poses(samples);
    for (std::size_t k = 0; k < samples; ++k)
      anim::evaluateCreature(c, static_cast<double>(k) * kStep, poses[k], scene.secondary);
    for (const Reference& r : references) {
      const std::string& part = c.parts[static_cast<std::size_t>(r.object)].name;
      const Fit f = fit(polypPath(poses, c, r.object, r.effector, r.relative), r.path, r.height);
      std::printf("%s %s: effector %.2f%% of its height (%s), span %.0f%%", name, part.c_str(),
                  100.0 * f.worst, r.relative ? "from its root" : "in the world", 100.0 * f.span);
      EXPECT_LT(f.worst, r.relative ? 0.035 : 0.015) << name << " " << part;
      EXPECT_GT(f.span, 0.8) << name << " " << part;
      if (!r.tip.empty()) {  // a detail: its tip, where its own velocity skinning shows — after the
        // prototype's first 2 s, while its running average of the effector's turn rises from rest
        // (Polyp's is the steady state, as a loop's must be)
        const int tip = c.parts[static_cast<std::size_t>(r.object)].jointCount() - 1;
        const Fit g = fit(polypPath(poses, c, r.object, tip, true), r.tip, r.height, 32);
        std::printf("; tip %.2f%%, span %.0f%%", 100.0 * g.worst, 100.0 * g.span);
        EXPECT_LT(g.worst, 0.035) << name << " " << part << "'s tip";
        EXPECT_GT(g.span, 0.8) << name << " " << part << "'s tip";
      }
      std::printf("\n");
    }
  }
}

// What a replay as the prototype played it sets — its stroke filter, its secondary model, details
// carried by one vertex — is saved and read back: the scene poses as it did, and a log's author
// can go on in Polyp from the file.
TEST(ReplayFidelity, APrototypeReplaySavesAndPlaysTheSame) {
  const anim::Scene scene =
      model::replayStrokeLog(model::loadStrokeLog(kData + "/prototype/logs/Example2_Flower.json"));
  const std::string file = testing::TempDir() + "/replayed.polyp";
  model::saveProject(scene, file);
  const anim::Scene back = model::loadProject(file);
  EXPECT_EQ(back.loopLength, 0.0);
  const anim::Part& petal = back.creatures.at(0).parts.at(3);
  EXPECT_EQ(petal.secondary.model, anim::SecondaryModel::Prototype);
  EXPECT_EQ(petal.attachment.carriedBy, anim::Attachment::CarriedBy::Vertex);
  for (const double t : {0.5, 3.3, 7.9}) {
    const anim::ScenePose a = anim::evaluate(scene, t), b = anim::evaluate(back, t);
    for (std::size_t j = 0; j < a.creatures[0].positions.size(); ++j)
      EXPECT_LT((a.creatures[0].positions[j] - b.creatures[0].positions[j]).norm(), 1e-9) << t << " " << j;
  }
}

// Issue 29: Polyp's own velocity skinning (the default model) makes a detail's tip lag as far as
// the prototype's law does for the same stroke: every detail of the nine logs with a drawn motion
// and bones past its effector, played alone on a still parent, its tip's displacement by own
// velocity skinning (RMS over 10 s) within 25% of the prototype's. (Before, 19–64% of it.) The
// prototype's law grows with the object's size in world units and Polyp's does not, so the
// tentacles of one scene, 31–37 units long, spread by their lengths' ratio.
TEST(ReplayFidelity, PolypsOwnVelocitySkinningLagsAsFarAsThePrototypes) {
  int compared = 0;
  for (const char* name : kLogs) {
    const anim::Scene scene = model::replayStrokeLog(
        model::loadStrokeLog(kData + "/prototype/logs/" + std::string(name) + ".json"));
    const anim::Creature& c = scene.creatures.at(0);
    for (std::size_t i = 0; i < c.parts.size(); ++i) {
      const anim::Part& p = c.parts[i];
      const anim::MotionLayer* own = p.layers.ownStroke(p);
      if (p.parent < 0 || !own || own->effector() + 1 >= p.jointCount()) continue;
      anim::Scene alone = scene;  // only this part moves
      for (std::size_t k = 0; k < c.parts.size(); ++k)
        if (k != i) alone.creatures[0].parts[k].layers.clear();
      const double prototype = ownLag(alone, i, anim::SecondaryModel::Prototype);
      const double polyp = ownLag(alone, i, anim::SecondaryModel::VelocitySkinning);
      ASSERT_GT(prototype, 0.01 * p.chainLength()) << name << " " << p.name;  // it does lag
      EXPECT_NEAR(polyp / prototype, 1.0, 0.25) << name << " " << p.name;
      ++compared;
    }
  }
  EXPECT_GE(compared, 100);
}
