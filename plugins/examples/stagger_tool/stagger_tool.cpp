// An example group-tool plugin (docs/plugins.md): the chosen parts start one after another, a
// tenth of a second apart, in the order they were chosen.

#include <QObject>

#include "polyp/plugin/api.h"

class StaggerToolPlugin : public QObject, public polyp::plugin::GroupTool {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID POLYP_GROUP_TOOL_IID FILE "manifest.json")
  Q_INTERFACES(polyp::plugin::GroupTool)

 public:
  std::string name() const override { return "Stagger"; }
  std::string description() const override { return "Start each part 0.1 s after the one before"; }
  polyp::anim::MotionChanges apply(const polyp::anim::Creature& creature, const std::vector<int>& parts,
                                   unsigned) const override {
    polyp::anim::MotionChanges changes;
    double start = 0.0;
    bool first = true;
    for (const int p : parts) {
      const polyp::anim::MotionStack& layers = creature.parts.at(static_cast<std::size_t>(p)).layers;
      if (layers.empty()) continue;  // any kind of motion: its layers shift together
      if (first) start = layers.lead()->start();
      changes.emplace_back(p, layers.startingAt(start));
      start += 0.1;
      first = false;
    }
    if (changes.empty()) throw polyp::anim::Error("none of the parts has a motion to stagger");
    return changes;
  }
};

#include "stagger_tool.moc"
