#pragma once
/// The Polyp plugin API (issue 7): one small interface per capability — importer, exporter,
/// secondary-motion model, group tool. A plugin is a Qt plugin (a shared library with a
/// Q_PLUGIN_METADATA block) whose class implements one or more of these interfaces; its manifest
/// (the JSON file named in Q_PLUGIN_METADATA) says who it is and which API it was built for. The
/// loader (registry.h) refuses a plugin built for another API version, with a message, before
/// running any of its code. docs/plugins.md shows how to write one.
///
/// Interfaces speak the libraries' own types (anim::Scene, anim::Creature), so a plugin links
/// polyp::anim (and polyp::model if it wants its helpers) and Qt6::Core.

#include <QtPlugin>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "polyp/anim/scene.h"
#include "polyp/anim/secondary_model.h"
#include "polyp/anim/tools.h"
#include "polyp/model/core/progress.h"

namespace polyp::plugin {

/// Bumped whenever an interface below changes; part of every IID.
inline constexpr int kApiVersion = 2;

/// What an export covers: the loop as one clip (glTF-like formats), or frames at `fps`.
struct ExportOptions {
  double fps = 30.0;
  bool frameRange = false;  ///< a range was asked for: frames first…last
  int first = 0, last = 0;
  double time = 0.0;  ///< without a range, formats of one frame show the scene at this time
  /// Keyframe reduction for clip formats (a fraction of the creature's size; 0: every sample), as
  /// model::GltfOptions says.
  double tolerance = 0.0;
};

/// Writes a scene to a file format. Throws anim::Error with a message a user can act on.
class Exporter {
 public:
  virtual ~Exporter() = default;
  /// Lower-case file extensions with the dot (".glb").
  virtual std::vector<std::string> extensions() const = 0;
  /// One line for menus and `polyp-cli plugins` ("glTF 2.0 with skin and animation").
  virtual std::string description() const = 0;
  virtual void write(const anim::Scene& scene, const std::filesystem::path& path,
                     const ExportOptions& options) const = 0;
};

/// Reads a file into a scene. Throws anim::Error naming what is wrong; adds what it did to `notes`.
class Importer {
 public:
  virtual ~Importer() = default;
  virtual std::vector<std::string> extensions() const = 0;
  virtual std::string description() const = 0;
  /// `progress` (may be empty) gets the fraction done; when it returns false, throw
  /// model::Cancelled.
  virtual anim::Scene read(const std::filesystem::path& path, std::vector<std::string>& notes,
                           const model::Progress& progress) const = 0;
};

/// A stateful secondary-motion model (simulates and bakes a loop; secondary_model.h).
class SecondaryModelProvider {
 public:
  virtual ~SecondaryModelProvider() = default;
  virtual std::shared_ptr<const anim::SecondaryMotionModel> model() const = 0;
};

/// A group tool: changes what moves the chosen parts of a creature — their motion layers
/// (motion/stack.h), whatever kinds they hold.
class GroupTool {
 public:
  virtual ~GroupTool() = default;
  virtual std::string name() const = 0;
  virtual std::string description() const = 0;
  /// The new layers of (some of) `parts`; `seed` for tools with a random element.
  virtual anim::MotionChanges apply(const anim::Creature& creature, const std::vector<int>& parts,
                                    unsigned seed) const = 0;
};

}  // namespace polyp::plugin

// The IIDs carry the API version: a plugin built against another one has another IID.
#define POLYP_EXPORTER_IID "org.polyp.Exporter/3"
#define POLYP_IMPORTER_IID "org.polyp.Importer/3"
#define POLYP_SECONDARY_MODEL_IID "org.polyp.SecondaryModel/3"
#define POLYP_GROUP_TOOL_IID "org.polyp.GroupTool/3"
Q_DECLARE_INTERFACE(polyp::plugin::Exporter, POLYP_EXPORTER_IID)
Q_DECLARE_INTERFACE(polyp::plugin::Importer, POLYP_IMPORTER_IID)
Q_DECLARE_INTERFACE(polyp::plugin::SecondaryModelProvider, POLYP_SECONDARY_MODEL_IID)
Q_DECLARE_INTERFACE(polyp::plugin::GroupTool, POLYP_GROUP_TOOL_IID)
