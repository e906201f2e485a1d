#pragma once
/// Finds, checks and loads plugins: the built-in ones (linked in, Qt static plugins) and those in
/// plugin folders, through the same path. A plugin is checked from its metadata before any of its
/// code runs: a known capability IID of this API version, and a manifest with a name and
/// "api": kApiVersion. A refused plugin stays listed with the reason. Secondary-motion models a
/// plugin provides are registered with libanim (anim::registerSecondaryModel) as it loads.

#include <filesystem>
#include <string>
#include <vector>

#include "polyp/plugin/api.h"

class QObject;

namespace polyp::plugin {

struct PluginInfo {
  std::string name;         ///< from the manifest
  std::string description;  ///< from the manifest
  std::string file;         ///< the library, or "built-in"
  std::string iid;
  std::vector<std::string> capabilities;  ///< "exporter", "importer", "secondary-model", "group-tool"
  bool loaded = false;
  /// Its reader runs in this process (a built-in reader of Polyp's own formats, whose manifest
  /// says "in_process"); every other importer's reads are contained (contained_read.h).
  bool inProcess = false;
  std::string error;  ///< why it was refused (empty when loaded)
};

class Registry {
 public:
  Registry();
  ~Registry();
  Registry(const Registry&) = delete;
  Registry& operator=(const Registry&) = delete;

  /// The built-in plugins (glTF, mesh files), then every plugin in each folder of
  /// defaultFolders().
  static Registry& instance();
  /// Loads every library in `folder` that looks like a plugin (refusals are recorded, not thrown).
  void loadFolder(const std::filesystem::path& folder);
  /// Loads one plugin library; returns its entry (loaded, or the reason it was refused).
  const PluginInfo& loadFile(const std::filesystem::path& file);

  const std::vector<PluginInfo>& plugins() const { return infos_; }
  /// The exporter (importer) for a file name's extension, or nullptr.
  const Exporter* exporterFor(const std::filesystem::path& file) const;
  const Importer* importerFor(const std::filesystem::path& file) const;
  std::vector<const Exporter*> exporters() const { return exporters_; }
  std::vector<const Importer*> importers() const { return importers_; }
  std::vector<const GroupTool*> groupTools() const { return groupTools_; }
  std::vector<std::shared_ptr<const anim::SecondaryMotionModel>> secondaryModels() const;
  /// Whether the importer's reads run in this process (PluginInfo::inProcess).
  bool readsInProcess(const Importer* importer) const;

  /// $POLYP_PLUGIN_PATH (folders separated by ':'), then <executable folder>/plugins.
  static std::vector<std::filesystem::path> defaultFolders();

 private:
  void add(QObject* instance, PluginInfo info);
  std::vector<PluginInfo> infos_;
  std::vector<const Exporter*> exporters_;
  std::vector<const Importer*> importers_;
  std::vector<const Importer*> inProcess_;
  std::vector<const GroupTool*> groupTools_;
  std::vector<const SecondaryModelProvider*> secondary_;
  std::vector<void*> loaders_;  ///< QPluginLoader*, kept so the libraries stay loaded
};

/// The exporter for `path` (by extension), or throws Error listing the extensions there are.
const Exporter& exporterFor(const std::filesystem::path& path);
/// The importer for `path`, or throws Error listing the extensions there are.
const Importer& importerFor(const std::filesystem::path& path);

}  // namespace polyp::plugin
