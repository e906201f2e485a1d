#pragma once
/// Logs recorded in the report's prototype (data/prototype/README.md): the strokes its users drew
/// on the objects of a prototype scene, and the history of paths, pastes and deletes. Replayed in
/// order on the same scene, a log gives the animation its author ended with.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "polyp/anim/scene.h"

namespace polyp::model {

/// An object and an effector as the log names them (objectIndex, linkIndex = joint number).
struct LogTarget {
  int object = 0;
  int effector = 0;
};

struct LogStroke {
  LogTarget on;
  int actionIndex = 0;  ///< the {"path"} action that drew it
  /// Samples in the object's root-bone frame (= Polyp's part frame), times on the stroke's own
  /// clock (seconds from its first sample).
  anim::Stroke stroke;
  double startTime = 0.0;  ///< scene time (s) of its first sample: the timeline when it was drawn
};

struct LogAction {
  enum class Kind { Path, Paste, Delete };
  Kind kind = Kind::Path;
  /// Path: the object drawn on; Paste: the referent first, then the targets; Delete: the objects.
  std::vector<LogTarget> targets;
};

struct StrokeLog {
  std::string source;  ///< the log's name, e.g. "Bend_Levels"
  std::string scene;   ///< a prototype scene name (prototype_scene.h)
  std::vector<LogStroke> strokes;
  std::vector<LogAction> actions;
};

/// True when the bytes look like a prototype log (a JSON object with "scene" and "actions"), so a
/// caller can tell one from a stroke file or a project before parsing it.
bool looksLikeStrokeLog(std::string_view bytes);

/// Parses a log; throws Error naming what is wrong (where in the file) — a scene Polyp does not
/// have, an object or effector outside it, strokes that do not pair with their path actions.
StrokeLog parseStrokeLog(std::string_view bytes);
StrokeLog loadStrokeLog(const std::filesystem::path& path);

struct ReplayReport {
  int strokes = 0, pastes = 0, deletes = 0;  ///< actions that applied
  std::vector<std::string> refused;          ///< actions that could not apply, each with why
  std::vector<std::string> animated;         ///< names of the parts moving at the end
};

/// Whose rules a replay plays the log by.
enum class ReplayRules {
  /// As the report's prototype played it (issue 29), so the log's author sees what they saw: every
  /// stroke filtered as it filtered (StrokeFilter::Prototype) and always mirrored into a
  /// back-and-forth; each trajectory on its own timeline (no scene loop: no cycle is retimed);
  /// secondary motion by its law and defaults (SecondaryModel::Prototype on every part: own
  /// velocity skinning on the details, none on the root object, no induced motion).
  Prototype,
  /// By Polyp's own rules: closed strokes detected, cycles fitted to one seamless scene loop,
  /// Polyp's secondary motion.
  Polyp,
};

/// The log's scene with every action applied in order: a path makes the stroke's motion on its
/// object (replacing any), a paste copies the referent's motion onto each target (scaled by the
/// ratio of heights, the target's effector as logged), a delete puts objects back at rest. By
/// Polyp's rules the scene loop is the longest cycle, so the result plays as one seamless loop.
anim::Scene replayStrokeLog(const StrokeLog& log, ReplayReport* report = nullptr,
                            ReplayRules rules = ReplayRules::Prototype);

}  // namespace polyp::model
