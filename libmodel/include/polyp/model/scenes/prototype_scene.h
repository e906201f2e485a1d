#pragma once
/// The report's prototype scenes (Test1, Test2, Anemone, Flower, Pole, Levels), rebuilt from the
/// layout its scene files give (data/prototype/scenes.json, compiled in): every object a tapered
/// tube on a 21-joint chain, in the prototype's world coordinates and object order, so part k is
/// the prototype's object k and a stroke recorded there lands on the same object here.

#include <string>
#include <string_view>
#include <vector>

#include "polyp/anim/scene.h"

namespace polyp::model {

/// The scene names as the prototype and its logs spell them.
const std::vector<std::string>& prototypeSceneNames();
/// The same, for messages: "Test1, Test2, Anemone, Flower, Pole, Levels".
std::string prototypeSceneList();

/// The demo name of a prototype scene ("Test1" → "test1", "Anemone" → "anemone-study"), and back
/// (either spelling, any case; empty when there is no such scene).
std::string prototypeDemoName(std::string_view scene);
std::string prototypeSceneName(std::string_view name);

/// The scene: one creature named after it, part k = object k ("body" or "stem", then
/// "tentacle_k", "petal_k", "branch_k", "leaf_k"), each child attached at the parent joint
/// nearest its root, the camera where the prototype's looks from (350 units along +z). Each tube
/// has `around` segments around (0: the skeletons alone, no mesh). Throws Error naming the
/// scenes there are when `name` is none of them.
anim::Scene buildPrototypeScene(std::string_view name, int around = 24);

/// Several of the prototype's flowers on one bed (report Figures 50–51, flowers that close at
/// different times): "bed" (a low horizontal root along x), then for each flower i "stem_i" (the
/// Flower's stem, rooted on the bed 80 units apart) and its ten petals "petal_i_k" (k = 1..10),
/// exactly as in the Flower scene. Throws Error unless 1 <= flowers <= 12.
anim::Scene buildFlowerBed(int flowers, int around = 24);

}  // namespace polyp::model
