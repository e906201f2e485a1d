// The built-in glTF plugin: loaded through the same interfaces and checks as any plugin from a
// folder (a Qt static plugin, listed by QPluginLoader::staticPlugins()).

#include <QObject>

#include "polyp/model/io/gltf.h"
#include "polyp/plugin/api.h"

using namespace polyp;
using namespace polyp::plugin;

class GltfPlugin : public QObject, public Exporter, public Importer {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID POLYP_EXPORTER_IID FILE "gltf.json")
  Q_INTERFACES(polyp::plugin::Exporter polyp::plugin::Importer)

 public:
  std::vector<std::string> extensions() const override { return {".glb", ".gltf"}; }
  std::string description() const override { return "glTF 2.0 with skin and animation"; }
  void write(const anim::Scene& scene, const std::filesystem::path& path,
             const ExportOptions& options) const override {
    if (options.frameRange) throw anim::Error("a glTF file holds the whole loop: no frame range for it");
    model::exportGltf(scene, path, {.fps = options.fps, .clipLength = 0.0, .tolerance = options.tolerance});
  }
  anim::Scene read(const std::filesystem::path& path, std::vector<std::string>& notes,
                   const model::Progress&) const override {
    return model::importGltf(path, &notes);
  }
};

#include "gltf_plugin.moc"
