// Every tool on every kind of motion (issue 27): the layer kinds × what the tools do to them —
// paste, timing, orientation, mirror, the scene loop, sync, rig edits, the file — each cell with
// what a user would see: the pose it gives (in closed form where there is one), its cycle, its
// start, the file reloading. And the defects the one model fixed, each with its test.

#include <gtest/gtest.h>

#include <functional>

#include "motion_test_helpers.h"
#include "polyp/anim/evaluate.h"
#include "polyp/anim/group.h"
#include "polyp/anim/groups.h"
#include "polyp/anim/motion/clip.h"
#include "polyp/anim/motion/drawn.h"
#include "polyp/anim/motion/joint.h"
#include "polyp/anim/motion/travel.h"
#include "polyp/anim/motion/wave.h"
#include "polyp/anim/secondary_model.h"
#include "polyp/anim/sync.h"
#include "polyp/anim/tools.h"
#include "polyp/model/io/project_file.h"
#include "polyp/model/rig/rig_edit.h"
#include "polyp/model/scenes/anemone.h"

using namespace polyp;
using anim::Vec3;

namespace {

constexpr int kTentacle = 1;  // tentacle_0 of the demo anemone: a straight chain of 21 joints along +y

using polyp_test::drawn;
using polyp_test::strokeOf;

/// The kinds, each as what moves tentacle_0.
struct Kind {
  std::string name;
  std::function<void(anim::Part&)> give;
};
const std::vector<Kind>& kinds() {
  static const std::vector<Kind> all = {
      {"bend",
       [](anim::Part& p) {
         anim::setOwnMotion(p, drawn(p, 15, anim::Deform::Bend,
                                     strokeOf(0.8, [](double f) { return Vec3(-8 + 16 * f, 20, 4 * f); })));
       }},
      {"stretch",
       [](anim::Part& p) {
         anim::setOwnMotion(p, drawn(p, 20, anim::Deform::Stretch,
                                     strokeOf(0.8, [](double f) { return Vec3(0.5 * f, 30 - 9 * f, 0); })));
       }},
      {"both",
       [](anim::Part& p) {
         anim::setOwnMotion(p, drawn(p, 20, anim::Deform::Both, strokeOf(0.8, [](double f) {
                                       return Vec3(10 * f, 30 - 6 * f, 2 * f);
                                     })));
       }},
      {"per-joint",
       [](anim::Part& p) {
         anim::setJointMotion(p, anim::makeJointMotion(p, 10, 20,
                                                       strokeOf(1.0,
                                                                [](double f) {
                                                                  const double a = 2 * M_PI * f;
                                                                  return Vec3(4 * std::sin(a), 30,
                                                                              4 * (1 - std::cos(a)));
                                                                }),
                                                       {}, 0.1));
       }},
      {"wave",
       [](anim::Part& p) {
         p.layers.set(anim::waveLayer(
             {.amplitude = 0.4, .wavelength = 0.7, .period = 1.1, .decay = 0.6, .startTime = 0.3}));
       }},
      {"clip",
       [](anim::Part& p) { p.layers.set(anim::clipLayer(polyp_test::swayClip(p.jointCount(), 0.4), 0.05)); }},
  };
  return all;
}

anim::Scene anemoneWith(const Kind& kind, int tentacles = 4) {
  anim::Scene scene;
  scene.creatures.push_back(model::buildAnemone({.tentacles = tentacles}));
  kind.give(scene.creatures[0].parts[kTentacle]);
  anim::refreshDerived(scene);
  return scene;
}

/// The part's chain in its own frame at t as its layers pose it (stretch applied): what a tool
/// changes, whatever carries the part.
std::vector<Vec3> local(const anim::Part& p, double t) {
  std::vector<Vec3> positions(p.restJoints.size());
  std::vector<anim::Quat> rotations(p.restJoints.size());
  anim::ChainPose pose{positions, rotations};
  p.layers.pose(p, t, pose);
  for (auto& q : positions) q = positions[0] + pose.stretch * (q - positions[0]);
  return positions;
}

double apart(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double d = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, (a[k] - b[k]).norm());
  return d;
}

const double kTimes[] = {0.0, 0.37, 0.81, 1.43};

}  // namespace

// Info says it moves, and what: every kind, has_motion for all.
TEST(MotionLayers, EveryKindMovesThePartAndSaysWhat) {
  for (const Kind& kind : kinds()) {
    const anim::Scene scene = anemoneWith(kind);
    const anim::Part& p = scene.creatures[0].parts[kTentacle];
    EXPECT_TRUE(p.animated()) << kind.name;
    EXPECT_EQ(p.layers.lead()->info().kind, kind.name == "per-joint" ? "per-joint" : kind.name);
    double moved = 0.0;
    for (const double t : kTimes) moved = std::max(moved, apart(local(p, t), p.restJoints));
    EXPECT_GT(moved, 1.0) << kind.name;
    EXPECT_GT(p.layers.longestCycle(), 0.5) << kind.name;
  }
}

// Paste to siblings: each sibling (the same chain) moves exactly as the source, every kind.
TEST(MotionLayers, PasteCarriesEveryKindToTheSiblings) {
  for (const Kind& kind : kinds()) {
    anim::Scene scene = anemoneWith(kind);
    anim::Creature& c = scene.creatures[0];
    const anim::Part source = c.parts[kTentacle];
    for (const int i : anim::siblingsOf(c, kTentacle)) {
      std::vector<std::string> refused;
      c.parts[static_cast<std::size_t>(i)].layers = source.layers.carriedTo(source, c.parts[i], &refused);
      EXPECT_TRUE(refused.empty()) << kind.name;
    }
    anim::refreshDerived(scene);
    for (const int i : anim::siblingsOf(c, kTentacle)) {
      const anim::Part& p = c.parts[static_cast<std::size_t>(i)];
      EXPECT_EQ(p.layers.lead()->info().kind, source.layers.lead()->info().kind) << kind.name;
      for (const double t : kTimes)
        EXPECT_LT(apart(local(p, t), local(source, t)), 1e-9) << kind.name << " " << p.name;
    }
  }
}

// Pasted onto a chain of another length, a kind keeps its character: a stretch still stretches
// (it used to arrive as a bend), a wave still waves, a clip still plays.
TEST(MotionLayers, PasteOntoALongerChainKeepsTheKind) {
  for (const Kind& kind : kinds()) {
    anim::Scene scene = anemoneWith(kind);
    const anim::Part& source = scene.creatures[0].parts[kTentacle];
    anim::Part longer = source;
    for (auto& q : longer.restJoints) q *= 1.5;
    longer.layers = source.layers.carriedTo(source, longer);
    EXPECT_EQ(longer.layers.lead()->info().kind, source.layers.lead()->info().kind) << kind.name;
    // The same shape, scaled: in part lengths the chains move alike.
    for (const double t : kTimes) {
      std::vector<Vec3> a = local(longer, t), b = local(source, t);
      for (auto& q : b) q *= 1.5;
      EXPECT_LT(apart(a, b), 0.05 * 45) << kind.name << " at " << t;
    }
  }
}

// Timing: a layer shifted by dt plays at t what it played at t − dt, every kind; the part's layers
// shift together.
TEST(MotionLayers, TimingShiftsEveryKind) {
  for (const Kind& kind : kinds()) {
    anim::Scene scene = anemoneWith(kind);
    const anim::Creature& c = scene.creatures[0];
    anim::TimingTool tool;
    tool.mode = anim::TimingMode::Random;
    tool.seed = 5;
    const anim::MotionChanges changes = anim::applyTiming(c, anim::singleUnits({kTentacle}), tool);
    ASSERT_EQ(changes.size(), 1u) << kind.name;
    anim::Part shifted = c.parts[kTentacle];
    shifted.layers = changes[0].second;
    const double dt = shifted.layers.lead()->start() - c.parts[kTentacle].layers.lead()->start();
    EXPECT_GT(std::abs(dt), 1e-3) << kind.name;
    for (const double t : kTimes)
      EXPECT_LT(apart(local(shifted, t), local(c.parts[kTentacle], t - dt)), 1e-9) << kind.name;
  }
}

// Orientation: turned by θ about its rest axis, the part's chain is the original turned by θ
// (the tentacles are straight along +y), every kind; mirrored across a plane through its axis,
// the original reflected; mirrored twice, the original.
TEST(MotionLayers, OrientationTurnsAndMirrorsEveryKind) {
  for (const Kind& kind : kinds()) {
    anim::Scene scene = anemoneWith(kind);
    const anim::Creature& c = scene.creatures[0];
    anim::OrientationTool tool;
    tool.mode = anim::OrientationMode::Random;
    tool.seed = 11;
    const anim::MotionChanges changes = anim::applyOrientation(c, anim::singleUnits({kTentacle}), tool);
    anim::Part turned = c.parts[kTentacle];
    turned.layers = changes.at(0).second;
    const double theta = turned.layers.lead()->turn().angle - c.parts[kTentacle].layers.lead()->turn().angle;
    EXPECT_GT(std::abs(theta), 1e-3) << kind.name;
    const Eigen::AngleAxisd about(theta, Vec3::UnitY());
    for (const double t : kTimes) {
      std::vector<Vec3> expected = local(c.parts[kTentacle], t);
      for (auto& q : expected) q = about * q;
      EXPECT_LT(apart(local(turned, t), expected), 1e-9) << kind.name << " at " << t;
    }
    anim::Part mirrored = c.parts[kTentacle];
    mirrored.layers = mirrored.layers.mirroredAcross(Vec3::UnitX(), 0.0);
    for (const double t : kTimes) {
      std::vector<Vec3> expected = local(c.parts[kTentacle], t);
      for (auto& q : expected) q.x() = -q.x();
      EXPECT_LT(apart(local(mirrored, t), expected), 1e-9) << kind.name << " at " << t;
    }
    mirrored.layers = mirrored.layers.mirroredAcross(Vec3::UnitX(), 0.0);
    EXPECT_FALSE(mirrored.layers.lead()->turn().mirror.has_value()) << kind.name;
    for (const double t : kTimes)
      EXPECT_LT(apart(local(mirrored, t), local(c.parts[kTentacle], t)), 1e-12) << kind.name;
  }
}

// The scene loop retimes every kind so the whole scene repeats: pose(t) = pose(t + loop), the
// secondary motion included.
TEST(MotionLayers, TheLoopRetimesEveryKind) {
  for (const Kind& kind : kinds()) {
    anim::Scene scene = anemoneWith(kind);
    scene.loopLength = 3.0;
    anim::refreshDerived(scene);
    const anim::MotionLayer& lead = *scene.creatures[0].parts[kTentacle].layers.lead();
    const double repeats = 3.0 / lead.playedPeriod();
    EXPECT_NEAR(repeats, std::round(repeats), 1e-9) << kind.name;
    for (const double t : kTimes) {
      const anim::ScenePose a = anim::evaluate(scene, t), b = anim::evaluate(scene, t + 3.0);
      double d = 0.0;
      for (std::size_t j = 0; j < a.creatures[0].positions.size(); ++j)
        d = std::max(d, (a.creatures[0].positions[j] - b.creatures[0].positions[j]).norm());
      EXPECT_LT(d, 1e-6) << kind.name << " at " << t;
    }
  }
}

// Sync: a drawn motion takes it; a kind without turns of its own refuses, naming itself.
TEST(MotionLayers, SyncTakesDrawnMotionsAndOthersSayWhyNot) {
  for (const Kind& kind : kinds()) {
    const anim::Scene scene = anemoneWith(kind);
    const anim::MotionLayer& lead = *scene.creatures[0].parts[kTentacle].layers.lead();
    if (lead.kind() == anim::LayerKind::Drawn) {
      EXPECT_TRUE(lead.synced(true)->isSynced()) << kind.name;
    } else {
      try {
        (void)lead.synced(true);
        ADD_FAILURE() << kind.name << " synced";
      } catch (const anim::Error& e) {
        EXPECT_NE(std::string(e.what()).find(lead.info().name), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("no turns"), std::string::npos) << e.what();
      }
    }
  }
}

// Rig edits: split beyond what drives the chain keeps the head's pose exactly (a bend, a wave, a
// clip); split inside it, the layer moves to the head's new tip or is dropped with its reason;
// merged back, the parent's layers play on the longer chain. Every result validates and poses.
TEST(MotionLayers, RigEditsCarryEveryKind) {
  for (const Kind& kind : kinds()) {
    const anim::Scene scene = anemoneWith(kind);
    const anim::Creature& c = scene.creatures[0];
    std::vector<std::string> notes;
    const anim::Creature split = model::splitPart(c, kTentacle, 17, &notes);
    EXPECT_NO_THROW(split.validate()) << kind.name;
    const anim::Part& head = split.parts[kTentacle];
    EXPECT_EQ(head.layers.empty(), false) << kind.name << ": " << (notes.empty() ? "" : notes[0]);
    if (kind.name == "bend" || kind.name == "wave" || kind.name == "clip") {
      for (const double t : kTimes) {
        std::vector<Vec3> before = local(c.parts[kTentacle], t);
        before.resize(18);
        EXPECT_LT(apart(local(head, t), before), 1e-9) << kind.name << " at " << t;
      }
    }
    const anim::Creature merged = model::mergeIntoParent(split, kTentacle + 1, &notes);
    EXPECT_NO_THROW(merged.validate()) << kind.name;
    EXPECT_FALSE(merged.parts[kTentacle].layers.empty()) << kind.name;
    anim::CreaturePose pose;
    anim::evaluateCreature(merged, 0.7, pose);
    for (const auto& q : pose.positions) ASSERT_TRUE(q.allFinite()) << kind.name;
  }
}

// The file: every kind saved (version 10) and loaded again poses the same, bit for bit.
TEST(MotionLayers, EveryKindRoundTripsThroughTheFile) {
  for (const Kind& kind : kinds()) {
    anim::Scene scene = anemoneWith(kind);
    anim::OrientationTool tool;
    tool.mode = anim::OrientationMode::Random;
    for (auto& [part, layers] :
         anim::applyOrientation(scene.creatures[0], anim::singleUnits({kTentacle}), tool))
      scene.creatures[0].parts[static_cast<std::size_t>(part)].layers =
          layers.mirroredAcross(Vec3::UnitZ(), 0.0);
    const std::string bytes = model::serializeProject(scene);
    const anim::Scene back = model::parseProject(bytes);
    EXPECT_EQ(model::serializeProject(back), bytes) << kind.name;
    for (const double t : kTimes)
      EXPECT_EQ(anim::evaluate(back, t).creatures[0].positions,
                anim::evaluate(scene, t).creatures[0].positions)
          << kind.name;
  }
}

// Where a kind means nothing it says so: a travel onto a detail, a wave or a stretch onto a rigid
// part, a travel on a detail in a file.
TEST(MotionLayers, KindsRefuseWhatTheyCannotDoNamingThemselves) {
  anim::Scene scene;
  scene.creatures.push_back(model::buildAnemone({.tentacles = 2}));
  anim::Creature& c = scene.creatures[0];
  c.parts[0].layers.set(anim::travelLayer(anim::makeTravel(
      c.parts[0], strokeOf(1.0, [](double f) { return Vec3(10 * std::sin(2 * M_PI * f), 0, 0); }), {}, 0.0)));
  kinds()[0].give(c.parts[0]);  // the body bends too
  std::vector<std::string> refused;
  const anim::MotionStack onto = c.parts[0].layers.carriedTo(c.parts[0], c.parts[1], &refused);
  EXPECT_EQ(onto.size(), 1u);  // the bend goes, the travel does not
  ASSERT_EQ(refused.size(), 1u);
  EXPECT_NE(refused[0].find("the travel"), std::string::npos) << refused[0];
  EXPECT_NE(refused[0].find("only a root part travels"), std::string::npos) << refused[0];
  anim::Part rigid = c.parts[2];
  rigid.rigid = true;
  for (const std::string name : {"wave", "stretch"}) {
    anim::Part source = c.parts[1];
    for (const Kind& k : kinds())
      if (k.name == name) k.give(source);
    try {
      (void)source.layers.carriedTo(source, rigid);
      ADD_FAILURE() << name << " went onto a rigid part";
    } catch (const anim::Error& e) {
      EXPECT_NE(std::string(e.what()).find("rigid"), std::string::npos) << e.what();
    }
  }
  anim::Creature detailTravels = c;
  detailTravels.parts[1].layers = c.parts[0].layers;  // a travel on a detail
  try {
    detailTravels.validate();
    ADD_FAILURE() << "a detail's travel validated";
  } catch (const anim::Error& e) {
    EXPECT_NE(std::string(e.what()).find("the travel"), std::string::npos) << e.what();
  }
}

// Defect (issue 27): re-rooting copied the body's travel onto a part that was no longer the root,
// so the saved project could not be reopened. The travel now goes with the creature's root.
TEST(MotionLayers, RerootingHandsTheTravelToTheNewRootAndTheFileReopens) {
  anim::Scene scene;
  scene.creatures.push_back(model::buildAnemone({.tentacles = 3}));
  anim::Creature& c = scene.creatures[0];
  c.parts[0].layers.set(anim::travelLayer(anim::makeTravel(c.parts[0],
                                                           strokeOf(2.0,
                                                                    [](double f) {
                                                                      const double a = 2 * M_PI * f;
                                                                      return Vec3(12 * std::sin(a),
                                                                                  3 * (1 - std::cos(a)), 0);
                                                                    }),
                                                           {}, 0.0)));
  anim::refreshDerived(scene);
  anim::Scene rerooted = scene;
  rerooted.creatures[0] = model::rerootAt(c, 2);
  EXPECT_NO_THROW(rerooted.creatures[0].validate());
  ASSERT_TRUE(anim::travelOf(rerooted.creatures[0].parts[0]));
  for (std::size_t i = 1; i < rerooted.creatures[0].parts.size(); ++i)
    EXPECT_FALSE(anim::travelOf(rerooted.creatures[0].parts[i])) << rerooted.creatures[0].parts[i].name;
  anim::Scene back = model::parseProject(model::serializeProject(rerooted));  // it reopens
  anim::refreshDerived(back);
  // The same journey: the whole creature is carried by the same shift as before.
  anim::CreaturePose was, is, wasAtRest, isAtRest;
  anim::evaluateBending(c, 0.6, was);
  anim::evaluateBending(c, 0.0, wasAtRest);
  anim::evaluateBending(back.creatures[0], 0.6, is);
  anim::evaluateBending(back.creatures[0], 0.0, isAtRest);
  const Vec3 shift = was.positions[0] - wasAtRest.positions[0];
  EXPECT_GT(shift.norm(), 1.0);
  for (std::size_t j = 0; j < is.positions.size(); ++j)
    EXPECT_LT((is.positions[j] - isAtRest.positions[j] - shift).norm(), 1e-9) << j;
}

// Defect (issue 27): split, merge and re-root kept an imported clip's keys at the old joint count,
// so the corrected creature did not validate.
TEST(MotionLayers, RigEditsResampleAnImportedClip) {
  anim::Creature c = model::buildAnemone({.tentacles = 3});
  for (auto& p : c.parts) p.layers.set(anim::clipLayer(polyp_test::swayClip(p.jointCount(), 0.4)));
  for (const anim::Creature& edited :
       {model::splitPart(c, kTentacle, 8),
        model::mergeIntoParent(model::splitPart(c, kTentacle, 8), kTentacle + 1), model::rerootAt(c, 2)}) {
    EXPECT_NO_THROW(edited.validate());
    for (const anim::Part& p : edited.parts) {
      if (const auto k = anim::clipOf(p)) {
        EXPECT_EQ(k->joints, p.jointCount()) << p.name;
      }
    }
  }
}

// Defect (issue 27): a mass-spring part that also stretched scaled its skin but not its joints.
TEST(MotionLayers, AMassSpringPartStretchesItsJointsWithItsSkin) {
  anim::Scene scene = anemoneWith(kinds()[1]);  // tentacle_0 stretches
  scene.creatures[0].parts[kTentacle].secondary.model = anim::SecondaryModel::MassSpring;
  anim::refreshDerived(scene);
  ASSERT_TRUE(scene.creatures[0].parts[kTentacle].baked);
  const int first = scene.creatures[0].jointOffsets()[kTentacle];
  const double rest = scene.creatures[0].parts[kTentacle].chainLength();
  for (const double t : kTimes) {
    const anim::CreaturePose pose = anim::evaluate(scene, t).creatures[0];
    const double s = pose.stretches[static_cast<std::size_t>(first)];
    double length = 0.0;
    for (int k = 1; k < 21; ++k) length += (pose.positions[first + k] - pose.positions[first + k - 1]).norm();
    EXPECT_NEAR(length, s * rest, 1e-6 * rest) << "t = " << t << ", s = " << s;
  }
}

// One rest pose for every kind: every part straight as rigged, the root where it stands.
TEST(MotionLayers, TheRestPoseClearsEveryKind) {
  for (const Kind& kind : kinds()) {
    anim::Scene scene = anemoneWith(kind);
    scene.creatures[0].parts[0].layers.set(anim::travelLayer(anim::makeTravel(
        scene.creatures[0].parts[0], strokeOf(1.0, [](double f) { return Vec3(20 * f, 0, 0); }), {}, 0.0)));
    anim::refreshDerived(scene);
    anim::Scene still = scene;
    for (auto& p : still.creatures[0].parts) p.layers.clear();
    EXPECT_EQ(anim::evaluateRest(scene).creatures[0].positions,
              anim::evaluate(still, 0.0).creatures[0].positions)
        << kind.name;
  }
}
