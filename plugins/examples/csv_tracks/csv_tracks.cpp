// An external example plugin (docs/plugins.md): exports every joint's world position per frame as
// CSV. Built on its own as a loadable module; Polyp finds it in a plugin folder.

#include <QObject>
#include <cmath>
#include <fstream>

#include "polyp/anim/evaluate.h"
#include "polyp/plugin/api.h"

class CsvTracksPlugin : public QObject, public polyp::plugin::Exporter {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID POLYP_EXPORTER_IID FILE "manifest.json")
  Q_INTERFACES(polyp::plugin::Exporter)

 public:
  std::vector<std::string> extensions() const override { return {".csv"}; }
  std::string description() const override { return "joint tracks as CSV"; }

  void write(const polyp::anim::Scene& scene, const std::filesystem::path& path,
             const polyp::plugin::ExportOptions& options) const override {
    // Frames: the range asked for, else the scene loop (one second when there is none).
    const double loop = scene.loopLength > 0.0 ? scene.loopLength : 1.0;
    const int first = options.frameRange ? options.first : 0;
    const int last = options.frameRange ? options.last : static_cast<int>(std::lround(loop * options.fps));
    std::ofstream out(path);
    if (!out) throw polyp::anim::Error("cannot write " + path.string());
    out << "time,joint,x,y,z\n";
    polyp::anim::CreaturePose pose;
    for (int f = first; f <= last; ++f) {
      const double t = f / options.fps;
      for (const auto& c : scene.creatures) {
        polyp::anim::evaluateCreature(c, t, pose, scene.secondary);
        std::size_t j = 0;
        for (const auto& part : c.parts) {
          for (int k = 0; k < part.jointCount(); ++k, ++j) {
            const auto& p = pose.positions[j];
            out << t << "," << part.name << "_j" << k << "," << p.x() << "," << p.y() << "," << p.z() << "\n";
          }
        }
      }
    }
    if (!out.flush()) throw polyp::anim::Error("cannot write " + path.string());
  }
};

#include "csv_tracks.moc"
