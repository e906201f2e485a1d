// A plugin built for another plugin API version (0): the loader must refuse it, with a message,
// without running its code.

#include <QObject>
#include <QtPlugin>
#include <cstdlib>

class OldExporter {
 public:
  virtual ~OldExporter() = default;
  virtual void write() const = 0;
};
#define OLD_EXPORTER_IID "org.polyp.Exporter/0"
Q_DECLARE_INTERFACE(OldExporter, OLD_EXPORTER_IID)

class WrongApiPlugin : public QObject, public OldExporter {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID OLD_EXPORTER_IID FILE "manifest.json")
  Q_INTERFACES(OldExporter)

 public:
  WrongApiPlugin() { std::abort(); }  // never constructed: refused from its metadata
  void write() const override {}
};

#include "wrong_api.moc"
