// The built-in mesh-file plugin (OpenMesh formats): the posed shape out, a mesh in (repaired and
// rigged). A Qt static plugin, loaded like any other.

#include <QObject>

#include "polyp/model/io/frames.h"
#include "polyp/model/io/mesh_io.h"
#include "polyp/model/rig/rig_pieces.h"
#include "polyp/model/shape/mesh_repair.h"
#include "polyp/plugin/api.h"

using namespace polyp;
using namespace polyp::plugin;

class MeshFilesPlugin : public QObject, public Exporter, public Importer {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID POLYP_EXPORTER_IID FILE "mesh_files.json")
  Q_INTERFACES(polyp::plugin::Exporter polyp::plugin::Importer)

 public:
  std::vector<std::string> extensions() const override { return {".obj", ".ply", ".stl", ".off"}; }
  std::string description() const override { return "the posed shape (OBJ, PLY, STL, OFF)"; }
  void write(const anim::Scene& scene, const std::filesystem::path& path,
             const ExportOptions& options) const override {
    if (!options.frameRange) {
      model::writeMesh(model::posedMesh(scene, options.time), path);
      return;
    }
    for (int f = options.first; f <= options.last; ++f)
      model::writeMesh(model::posedMesh(scene, f / options.fps), model::framePath(path, f));
  }
  anim::Scene read(const std::filesystem::path& path, std::vector<std::string>& notes,
                   const model::Progress& progress) const override {
    anim::Scene scene;  // one creature per separate piece (rig_pieces.h)
    scene.creatures = model::rigPieces(model::readMesh(path), path.stem().string(), notes, {}, {}, progress);
    return scene;
  }
};

#include "mesh_files_plugin.moc"
