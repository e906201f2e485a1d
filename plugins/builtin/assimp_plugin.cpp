// The built-in Assimp importer: skinned files in the formats game engines and asset stores ship
// (FBX above all) are read by Assimp, written by Assimp's own glTF 2 exporter to bytes in memory,
// and imported from those bytes as any glTF file is (one path for every skeleton, docs/import.md).
// A Qt static plugin, loaded like any other.

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <QObject>
#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/ProgressHandler.hpp>

#include "polyp/anim/message.h"
#include "polyp/model/core/progress.h"
#include "polyp/model/io/gltf.h"
#include "polyp/plugin/api.h"

using namespace polyp;
using namespace polyp::plugin;

namespace {

/// Assimp's reading progress (0–80% of the import), and cancel.
class Reporter : public Assimp::ProgressHandler {
 public:
  explicit Reporter(const model::Progress& progress) : progress_(progress) {}
  bool Update(float fraction) override {
    cancelled_ = cancelled_ || (progress_ && !progress_(0.8 * std::clamp(fraction, 0.0f, 1.0f), "reading"));
    return !cancelled_;
  }
  bool cancelled() const { return cancelled_; }

 private:
  model::Progress progress_;
  bool cancelled_ = false;
};

bool hasBones(const aiScene& scene) {
  for (unsigned i = 0; i < scene.mNumMeshes; ++i)
    if (scene.mMeshes[i]->mNumBones > 0) return true;
  return false;
}

/// FBX keeps its unit in the file (UnitScaleFactor: centimetres per unit): the scene is scaled to
/// metres, glTF's unit (Blender's FBX of a 1.5 m creature reads 150 units tall otherwise).
double metresPerUnit(const aiScene& scene) {
  if (!scene.mMetaData) return 1.0;
  double cm = 0.0;
  float cmFloat = 0.0f;
  if (!scene.mMetaData->Get("UnitScaleFactor", cm)) {
    if (!scene.mMetaData->Get("UnitScaleFactor", cmFloat)) return 1.0;
    cm = cmFloat;
  }
  return std::isfinite(cm) && cm > 0.0 ? cm / 100.0 : 1.0;
}

}  // namespace

class AssimpPlugin : public QObject, public Importer {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID POLYP_IMPORTER_IID FILE "assimp.json")
  Q_INTERFACES(polyp::plugin::Importer)

 public:
  std::vector<std::string> extensions() const override {
    return {".fbx", ".dae", ".x", ".ms3d", ".smd", ".md5mesh", ".b3d"};
  }
  std::string description() const override { return "skinned FBX, COLLADA and more (Assimp)"; }
  anim::Scene read(const std::filesystem::path& path, std::vector<std::string>& notes,
                   const model::Progress& progress) const override {
    Assimp::Importer importer;
    auto* reporter = new Reporter(progress);  // the importer owns its handler
    importer.SetProgressHandler(reporter);
    const aiScene* scene =
        importer.ReadFile(path.string(), aiProcess_Triangulate | aiProcess_LimitBoneWeights |
                                             aiProcess_ValidateDataStructure | aiProcess_SortByPType);
    if (reporter->cancelled()) throw model::Cancelled();
    if (!scene)
      throw anim::Error(
          anim::message(path.string(), ": Assimp could not read it: ", importer.GetErrorString()));
    if (!hasBones(*scene))
      throw anim::Error(anim::message(path.string(),
                                      ": no mesh in it is skinned (no bones): export it as OBJ, PLY or STL "
                                      "and use Import Mesh and Rig to rig it"));
    if (path.extension() == ".fbx" || path.extension() == ".FBX") {
      const double scale = metresPerUnit(*scene);
      if (scale != 1.0) {
        aiMatrix4x4 s;
        aiMatrix4x4::Scaling(aiVector3D(static_cast<ai_real>(scale)), s);
        aiNode* root = importer.GetScene()->mRootNode;
        root->mTransformation = s * root->mTransformation;
        notes.push_back(anim::message("FBX units of ", scale * 100.0, " cm scaled to metres"));
      }
    }
    Assimp::Exporter exporter;
    const aiExportDataBlob* blob = exporter.ExportToBlob(scene, "glb2");
    if (!blob)
      throw anim::Error(
          anim::message(path.string(), ": Assimp could not convert it to glTF: ", exporter.GetErrorString()));
    if (progress && !progress(0.9, "building the creature")) throw model::Cancelled();
    try {
      const std::string_view bytes(static_cast<const char*>(blob->data), blob->size);
      return model::importGltfBytes(bytes, path.stem().string(), &notes);
    } catch (const model::Cancelled&) {
      throw;
    } catch (const anim::Error& e) {
      throw anim::Error(path.string() + ": " + e.what());
    }
  }
};

#include "assimp_plugin.moc"
