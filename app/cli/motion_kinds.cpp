// polyp-cli wave: motions beyond bending (issue 19), laid over what the part already does.

#include <cmath>
#include <iostream>
#include <optional>

#include "commands.h"
#include "polyp/anim/message.h"
#include "polyp/anim/motion/wave.h"
#include "polyp/anim/sync.h"
#include "polyp/model/io/project_file.h"

namespace polyp::cli {

using anim::Error;
using anim::message;

int wave(const Args& args) {
  args.allow({"part", "amplitude", "wavelength", "period", "decay", "at", "axis", "off", "o"});
  if (args.positional().size() != 1) throw Error("expected one project file");
  const std::string names = args.required("part");
  const std::string out = args.required("o");
  anim::Scene scene = model::loadProject(args.positional()[0]);
  std::optional<anim::TravellingWave> wave;
  if (!args.flag("off")) {
    anim::TravellingWave w;
    if (!args.value("amplitude")) throw Error("missing option --amplitude (degrees)");
    w.amplitude = args.number("amplitude", 0.0) * M_PI / 180.0;
    w.wavelength = args.number("wavelength", 1.0);
    w.period = args.number("period", 1.0);
    if (!args.value("period")) throw Error("missing option --period (seconds)");
    w.decay = args.number("decay", 1.0);
    w.startTime = args.number("at", 0.0);
    w.axis = vectorOption(args, "axis", anim::Vec3::UnitZ());
    anim::checkWave(w);
    w.axis.normalize();
    wave = w;
  }
  for (const std::string& name : commaList(names)) {
    bool found = false;
    for (auto& creature : scene.creatures) {
      const int i = creature.findPart(name);
      if (i < 0) continue;
      anim::Part& part = creature.parts[static_cast<std::size_t>(i)];
      if (wave && part.rigid) throw Error(message("part '", name, "' is rigid: it cannot wave"));
      if (wave)
        part.layers.set(anim::waveLayer(*wave));
      else
        part.layers.remove(anim::Stage::Wave);
      found = true;
    }
    if (!found) throw Error(message("unknown part '", name, "'"));
  }
  anim::refreshDerived(scene);
  model::saveProject(scene, out);
  return 0;
}

}  // namespace polyp::cli
