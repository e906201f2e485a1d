// Named groups and groups of groups (issue 5), and the orientation and timing tools applied per
// unit: the petals of one flower share their timing while the flowers differ.

#include "polyp/anim/groups.h"

#include <gtest/gtest.h>

#include "polyp/anim/group.h"
#include "polyp/anim/motion/drawn.h"
#include "polyp/anim/tools.h"
#include "polyp/model/scenes/coral.h"

using namespace polyp::anim;

namespace {

/// A coral of 4 branches ("flowers") with 5 polyps ("petals") each, every polyp swinging, with
/// one group per flower and a group of the flowers.
Creature flowers() {
  Creature c = polyp::model::buildCoral({.branches = 4, .polyps = 5});
  Part& first = c.parts[static_cast<std::size_t>(c.findPart("polyp_0_0"))];
  Stroke s;
  for (int k = 0; k <= 25; ++k) s.samples.push_back({k * 0.02, Vec3(4.0 * std::sin(0.06 * k), 6.0, 0.0)});
  setOwnMotion(first, makeMotion(first, 5, s, {}, 0.0));
  Group all{"flowers", {}, {}};
  for (int b = 0; b < 4; ++b) {
    Group flower{"flower_" + std::to_string(b), {}, {}};
    for (int p = 0; p < 5; ++p) {
      const int i = c.findPart("polyp_" + std::to_string(b) + "_" + std::to_string(p));
      flower.parts.push_back(i);
      if (!ownMotion(c.parts[static_cast<std::size_t>(i)]))
        setOwnMotion(c.parts[static_cast<std::size_t>(i)],
                     pasteMotion(first, c.parts[static_cast<std::size_t>(i)]));
    }
    c.groups = withGroup(c, flower);
    all.groups.push_back(b);
  }
  c.groups = withGroup(c, all);
  return c;
}

void applyTo(Creature& c, const MotionChanges& changes) {
  for (const auto& [part, layers] : changes) c.parts[static_cast<std::size_t>(part)].layers = layers;
}

}  // namespace

TEST(Groups, MembersAreCollectedThroughSubGroups) {
  const Creature c = flowers();
  const int all = c.findGroup("flowers");
  ASSERT_GE(all, 0);
  EXPECT_EQ(groupMembers(c, all).size(), 20u);
  EXPECT_EQ(groupMembers(c, c.findGroup("flower_2")).size(), 5u);
  const auto units = groupUnits(c, all);
  ASSERT_EQ(units.size(), 4u);  // per sub-group
  for (const auto& unit : units) EXPECT_EQ(unit.size(), 5u);
  EXPECT_EQ(groupUnits(c, c.findGroup("flower_1")).size(), 5u);  // a plain group: per part
}

TEST(Groups, PetalsOfOneFlowerShareTimingFlowersDiffer) {
  Creature c = flowers();
  TimingTool tool;
  tool.mode = TimingMode::Random;
  tool.seed = 42;
  applyTo(c, applyTiming(c, groupUnits(c, c.findGroup("flowers")), tool));
  std::vector<double> flowerStart;
  for (int b = 0; b < 4; ++b) {
    const auto petals = groupMembers(c, c.findGroup("flower_" + std::to_string(b)));
    const Motion& m0 = *ownMotion(c.parts[static_cast<std::size_t>(petals.front())]);
    for (const int i : petals) {
      const Motion& m = *ownMotion(c.parts[static_cast<std::size_t>(i)]);
      EXPECT_EQ(m.startTime, m0.startTime);
      // Same timing seen where it matters: every petal at the same phase of its cycle, always.
      for (double t : {0.13, 0.71, 1.9}) EXPECT_NEAR(m.cycleTime(t), m0.cycleTime(t), 1e-12);
    }
    for (const double other : flowerStart) EXPECT_GT(std::abs(other - m0.startTime), 1e-3);
    flowerStart.push_back(m0.startTime);
  }
  // Reproducible from the seed; another seed differs.
  Creature again = flowers();
  applyTo(again, applyTiming(again, groupUnits(again, again.findGroup("flowers")), tool));
  Creature other = flowers();
  tool.seed = 43;
  applyTo(other, applyTiming(other, groupUnits(other, other.findGroup("flowers")), tool));
  const int probe = c.findPart("polyp_3_1");
  EXPECT_EQ(ownMotion(again.parts[static_cast<std::size_t>(probe)])->startTime,
            ownMotion(c.parts[static_cast<std::size_t>(probe)])->startTime);
  EXPECT_NE(ownMotion(other.parts[static_cast<std::size_t>(probe)])->startTime,
            ownMotion(c.parts[static_cast<std::size_t>(probe)])->startTime);
}

TEST(Groups, RandomOrientationPerSubGroupAndPerPart) {
  Creature c = flowers();
  OrientationTool tool;
  tool.mode = OrientationMode::Random;
  applyTo(c, applyOrientation(c, groupUnits(c, c.findGroup("flowers")), tool));
  const auto petals = groupMembers(c, c.findGroup("flower_0"));
  for (const int i : petals) {
    EXPECT_EQ(ownMotion(c.parts[static_cast<std::size_t>(i)])->orientation,
              ownMotion(c.parts[static_cast<std::size_t>(petals[0])])->orientation);
  }
  // A plain group: every part its own angle.
  applyTo(c, applyOrientation(c, groupUnits(c, c.findGroup("flower_0")), tool));
  EXPECT_NE(ownMotion(c.parts[static_cast<std::size_t>(petals[0])])->orientation,
            ownMotion(c.parts[static_cast<std::size_t>(petals[1])])->orientation);
}

TEST(Groups, ToolsRefuseAPartWithoutMotionAndChangeNothing) {
  Creature c = flowers();
  const int body = c.findPart("body");
  TimingTool tool;
  tool.mode = TimingMode::Random;
  try {
    (void)applyTiming(c, {{c.findPart("polyp_0_0")}, {body}}, tool);
    FAIL() << "timing a part without motion was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("part 'body' has no motion to time"), std::string::npos) << e.what();
  }
  OrientationTool global;
  global.mode = OrientationMode::Global;
  EXPECT_THROW((void)applyOrientation(c, {{1}}, global), Error);  // needs a reference
}

TEST(Groups, CyclesRepeatsAndBadIndicesAreRefused) {
  Creature c = flowers();
  const int all = c.findGroup("flowers");
  Group loop = c.groups[0];
  loop.groups = {all};  // flower_0 ⊂ flowers ⊂ flower_0
  try {
    (void)withGroup(c, loop);
    FAIL() << "a cycle was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("contains itself"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)withGroup(c, Group{"bad", {999}, {}}), Error);
  EXPECT_THROW((void)withGroup(c, Group{"", {1}, {}}), Error);
  EXPECT_EQ(c.groups.size(), 5u);  // unchanged
  // Replacing a group of the same name keeps one group.
  EXPECT_EQ(withGroup(c, Group{"flower_0", {1}, {}}).size(), 5u);
}

TEST(Groups, RemovingAGroupRenumbersTheOthers) {
  Creature c = flowers();
  c.groups = withoutGroup(c, c.findGroup("flower_1"));
  ASSERT_EQ(c.groups.size(), 4u);
  const Group& all = c.groups[static_cast<std::size_t>(c.findGroup("flowers"))];
  ASSERT_EQ(all.groups.size(), 3u);
  std::vector<std::string> names;
  for (const int g : all.groups) names.push_back(c.groups[static_cast<std::size_t>(g)].name);
  EXPECT_EQ(names, (std::vector<std::string>{"flower_0", "flower_2", "flower_3"}));
  EXPECT_NO_THROW(validateGroups(c));
}

TEST(Groups, StrokeTimingGivesAUnitTheMeanOfItsParts) {
  Creature c = flowers();
  Stroke gradient;  // world-space line across the coral, one second long
  for (int k = 0; k <= 10; ++k) gradient.samples.push_back({0.1 * k, Vec3(-100.0 + 20.0 * k, 60.0, 0.0)});
  TimingTool tool;
  tool.mode = TimingMode::Stroke;
  tool.stroke = gradient;
  tool.reference = c.findPart("polyp_0_0");
  const auto units = groupUnits(c, c.findGroup("flowers"));
  const MotionChanges changes = applyTiming(c, units, tool);
  const double base = ownMotion(c.parts[static_cast<std::size_t>(tool.reference)])->startTime;
  double mean = 0.0;
  for (const int i : units[2]) mean += strokeTimingOffset(c, i, gradient) / 5.0;
  for (const auto& [part, layers] : changes) {
    if (std::find(units[2].begin(), units[2].end(), part) != units[2].end()) {
      EXPECT_NEAR(layers.lead()->start(), base + mean, 1e-12);
    }
  }
}
