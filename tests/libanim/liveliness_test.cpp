// Issue 29: secondary motion as lively as the report's (Figures 47, 53, 54). The demo anemone's
// body swept 0.6 of its length in 0.4 s and back made its tentacles turn at most 0.4° between
// consecutive bones and lean like rods; now they curl, less at a slower swing, and never fold
// (secondary_test: FastSwingsNeverFoldADetail).

#include "liveliness.h"

#include <gtest/gtest.h>

#include "polyp/model/scenes/anemone.h"
#include "polyp/model/scenes/coral.h"

using namespace polyp;

TEST(Liveliness, AFastSwingCurlsTheTentaclesASlowerOneLess) {
  const std::vector<std::pair<std::string, anim::Creature>> demos = {{"anemone", model::buildAnemone({})},
                                                                     {"coral", model::buildCoral({})}};
  for (const auto& [name, rest] : demos) {
    double last = 1e9;
    for (const double seconds : {0.4, 1.0, 3.0}) {
      const test::Liveliness l = test::overSwing(test::swinging(rest, seconds), seconds);
      if (seconds == 0.4) {
        EXPECT_GT(l.bendDeg, 1.2) << name << ": the largest turn between consecutive bones";
        EXPECT_GT(l.curl, 0.05) << name << ": the tip off the leaning chain, in tentacle lengths";
      }
      EXPECT_LT(l.curl, last) << name << ": a " << seconds << " s swing curls less than a faster one";
      EXPECT_LT(l.bendDeg, 40.0) << name;
      last = l.curl;
    }
  }
}
