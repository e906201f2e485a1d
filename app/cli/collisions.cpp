// polyp-cli collisions: where parts pass through each other over the loop (issue 30).

#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "polyp/anim/collision.h"
#include "polyp/anim/message.h"
#include "polyp/model/io/project_file.h"

namespace polyp::cli {

int collisions(const Args& args) {
  args.allow({"samples", "depth", "json", "resolve", "margin"});
  if (args.positional().size() != 1) throw anim::Error("expected one project file");
  anim::Scene scene = model::loadProject(args.positional()[0]);
  if (args.flag("resolve"))  // with contact between parts resolved in the pose (issue 30)
    anim::enableContact(scene, args.number("margin", 0.0));
  const auto samples = static_cast<int>(args.integer("samples", 12, 1, 100000));
  const double depth = args.number("depth", 0.25);
  const anim::CollisionShape shape = anim::collisionShape(scene);
  const anim::PenetrationSurvey survey = anim::surveyPenetration(scene, shape, samples, depth);
  const auto name = [&](const std::pair<int, int>& part) {
    const anim::Creature& c = scene.creatures[static_cast<std::size_t>(part.first)];
    const std::string& p = c.parts[static_cast<std::size_t>(part.second)].name;
    return scene.creatures.size() > 1 ? c.name + "/" + p : p;
  };
  if (args.flag("json")) {
    nlohmann::json doc = {{"samples", samples},
                          {"length", survey.length},
                          {"threshold", depth},
                          {"frames_through", survey.framesThrough},
                          {"deepest", survey.worst},
                          {"capsules", shape.capsules.size()},
                          {"rest_contacts", shape.restContacts.size()},
                          {"pairs", nlohmann::json::array()},
                          {"frames", nlohmann::json::array()}};
    for (const auto& [a, b] : survey.partPairs) doc["pairs"].push_back({name(a), name(b)});
    for (std::size_t k = 0; k < survey.times.size(); ++k)
      doc["frames"].push_back({{"time", survey.times[k]}, {"deepest", survey.deepest[k]}});
    std::cout << doc.dump(2) << "\n";
    return 0;
  }
  std::cout << std::setprecision(3) << "samples=" << samples << " over " << survey.length << " s"
            << " frames_through=" << survey.framesThrough << " deepest=" << survey.worst
            << " part_pairs=" << survey.partPairs.size() << " (deeper than " << depth
            << " of the thinner radius; " << shape.capsules.size() << " capsules, "
            << shape.restContacts.size() << " pairs touching at rest left out)\n";
  for (const auto& [a, b] : survey.partPairs) std::cout << "  " << name(a) << " through " << name(b) << "\n";
  return 0;
}

}  // namespace polyp::cli
