// polyp: the desktop app. `polyp [FILE.polyp] [--screenshot OUT.png --time T [--whole-window]]
// [--benchmark-frames N]`.

#include <QApplication>
#include <QCommandLineParser>
#include <QSurfaceFormat>
#include <QTimer>
#include <iostream>

#include <QDateTime>
#include <QFile>
#include <QFileInfo>
#include <QMessageBox>

#include "autosave.h"
#include "frame_benchmark.h"
#include "main_window.h"
#include "viewport.h"

int main(int argc, char** argv) {
  // VTK needs an OpenGL 3.2 core context (docs/architecture.md, build facts).
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  QSurfaceFormat::setDefaultFormat(format);

  QApplication app(argc, argv);
  QApplication::setApplicationName("Polyp");
  QApplication::setOrganizationName("Polyp");
  QApplication::setApplicationVersion(POLYP_VERSION);

  QCommandLineParser parser;
  parser.setApplicationDescription("Sketch cyclic animations of organic shapes.");
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument("project", "A .polyp project to open (default: the demo anemone).");
  QCommandLineOption screenshot("screenshot", "Render one frame to <png> and quit.", "png");
  QCommandLineOption time("time", "Scene time of the screenshot, in seconds.", "seconds", "0");
  QCommandLineOption view("view", "Camera direction for the screenshot: x,y,z (looking toward the origin).",
                          "x,y,z");
  parser.addOption(view);
  QCommandLineOption whole("whole-window", "The screenshot shows the whole window, not only the 3D view.");
  parser.addOption(whole);
  parser.addOption(screenshot);
  parser.addOption(time);
  QCommandLineOption benchmark(
      "benchmark-frames",
      "Play <n> frames as fast as the window shows them, print frames per second and "
      "the median milliseconds of each stage as JSON, and quit.",
      "n");
  parser.addOption(benchmark);
  parser.process(app);

  // Before the window takes the session lock: did the last session end without closing?
  const bool batch = parser.isSet(screenshot) || parser.isSet(benchmark);
  const auto recovery = batch ? polyp::app::Autosave::Recovery{} : polyp::app::Autosave::recoverable();
  polyp::app::MainWindow window;
  if (!parser.positionalArguments().isEmpty() &&
      !window.openProject(parser.positionalArguments().first(), !batch)) {
    if (batch) {
      std::cerr << "polyp: cannot open " << parser.positionalArguments().first().toStdString() << "\n";
      return 1;
    }
  }
  window.show();
  if (!recovery.autosave.isEmpty()) {
    const QString when = QFileInfo(recovery.autosave).lastModified().toString(Qt::TextDate);
    const auto answer = QMessageBox::question(
        &window, QObject::tr("Recover unsaved work?"),
        QObject::tr("Polyp did not close properly last time. Recover the work autosaved %1%2?")
            .arg(when, recovery.file.isEmpty() ? QString() : QObject::tr(" for %1").arg(recovery.file)),
        QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes);
    if (answer == QMessageBox::Yes)
      window.recover(recovery.autosave, recovery.file);
    else
      QFile::remove(recovery.autosave);
  }
  if (parser.isSet(screenshot)) {
    window.document()->setPlaying(false);  // the still picture at that time
    window.document()->setTime(parser.value(time).toDouble());
    if (parser.isSet(view)) {
      const QStringList xyz = parser.value(view).split(',');
      if (xyz.size() == 3)
        window.viewport()->frameAll({xyz[0].toDouble(), xyz[1].toDouble(), xyz[2].toDouble()});
    }
    QTimer::singleShot(300, &window, [&] {
      const QImage image =
          parser.isSet(whole) ? window.grab().toImage() : window.viewport()->grabFramebuffer();
      const bool ok = image.save(parser.value(screenshot));
      if (!ok) std::cerr << "polyp: cannot write " << parser.value(screenshot).toStdString() << "\n";
      QApplication::exit(ok ? 0 : 1);
    });
  }
  if (parser.isSet(benchmark)) {
    bool ok = false;
    const int frames = parser.value(benchmark).toInt(&ok);
    if (!ok || frames < 1 || frames > 1000000) {
      std::cerr << "polyp: --benchmark-frames expects a number of frames from 1 to 1000000\n";
      return 1;
    }
    auto* run = new polyp::app::FrameBenchmark(&window, frames, [](const polyp::app::FrameReport& report) {
      std::cout << report.json().toStdString() << std::endl;
      QApplication::exit(0);
    });
    QTimer::singleShot(500, &window, [run] { run->start(); });  // once the window has shown itself
  }
  return QApplication::exec();
}
