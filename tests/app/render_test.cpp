// Offscreen rendering (issue 7): a frame of the animated demo matches its baseline image within a
// tolerance; a video without ffmpeg is refused with a message saying so.

#include <QImage>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>
#include <nlohmann/json.hpp>

#include "gui_helpers.h"

class RenderTest : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;

  int cli(const QStringList& args, QString* err = nullptr, const QProcessEnvironment& env = {}) {
    QProcess p;
    if (!env.isEmpty()) p.setProcessEnvironment(env);
    p.start(POLYP_CLI, args);
    p.waitForFinished(120000);
    if (err) *err = QString::fromUtf8(p.readAllStandardError());
    return p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
  }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    QCOMPARE(cli({"demo", "anemone", "--animated", "-o", dir_.filePath("a.polyp")}), 0);
  }

  // Frame 30 (t = 1 s) of the animated demo, 320×240, against tests/baselines/. Software GL
  // (Mesa) renders the same pixels run after run; the tolerance absorbs driver-level noise: a mean
  // difference under 2 of 255 per channel, under 1% of pixels off by more than 24.
  void aDemoFrameMatchesItsBaseline() {
    QString err;
    QCOMPARE(cli({"render", dir_.filePath("a.polyp"), "-o", dir_.filePath("frames"), "--frames", "30:30",
                  "--size", "320x240"},
                 &err),
             0);
    const QImage frame(dir_.filePath("frames/frame_0030.png"));
    QVERIFY2(!frame.isNull(), qPrintable(err));
    QCOMPARE(frame.size(), QSize(320, 240));
    const QString mismatch = gui_test::baselineMismatch(frame, "render_demo_f30.png");
    QVERIFY2(mismatch.isEmpty(), qPrintable(mismatch));
    const QImage a = frame.convertToFormat(QImage::Format_RGB32);
    int creature = 0;
    for (int y = 0; y < a.height(); ++y) {
      for (int x = 0; x < a.width(); ++x) {
        const QColor p = a.pixelColor(x, y);
        creature += p.red() > p.blue() ? 1 : 0;  // the warm body against the blue water
      }
    }
    const double pixels = a.width() * a.height();
    QVERIFY2(creature > pixels * 0.05, "the creature is missing from the frame");
    // A frame later in the loop shows a different pose.
    QCOMPARE(cli({"render", dir_.filePath("a.polyp"), "-o", dir_.filePath("later"), "--frames", "75:75",
                  "--size", "320x240"}),
             0);
    QVERIFY(QImage(dir_.filePath("later/frame_0075.png")).convertToFormat(QImage::Format_RGB32) != a);
  }

  // issue 28: an imported creature is drawn with its base-colour texture, not in clay. Blender's
  // creature.glb wears an 8×8 checker of orange-red and sea blue: both show, in pixels that
  // neither the water, nor clay, nor any part colour gives — the same creature with its look
  // taken out of the file has next to none.
  void aTexturedCreatureShowsItsTexture() {
    const QString fixture = QString(POLYP_SOURCE_DIR) + "/tests/fixtures/rigs/creature.glb";
    QString err;
    QCOMPARE(cli({"import", fixture, "-o", dir_.filePath("textured.polyp")}, &err), 0);
    QFile file(dir_.filePath("textured.polyp"));
    QVERIFY(file.open(QIODevice::ReadOnly));
    nlohmann::json project = nlohmann::json::parse(file.readAll().toStdString());
    for (const char* key : {"image", "uvs_f32x2", "textured_u8", "colours_f32x4"})
      project["scene"]["creatures"][0]["mesh"].erase(key);
    QFile clay(dir_.filePath("clay.polyp"));
    QVERIFY(clay.open(QIODevice::WriteOnly));
    clay.write(QByteArray::fromStdString(project.dump()));
    clay.close();
    const auto frame = [&](const QString& name) {
      QString why;
      const int status = cli({"render", dir_.filePath(name + ".polyp"), "-o", dir_.filePath(name), "--frames",
                              "0:0", "--size", "640x480"},
                             &why);
      if (status != 0) qWarning("%s", qPrintable(why));
      return QImage(dir_.filePath(name + "/frame_0000.png")).convertToFormat(QImage::Format_RGB32);
    };
    // Lit, the checker's squares are about (130, 57, 43) and (40, 80, 150).
    const auto count = [](const QImage& image, bool warm) {
      int n = 0;
      for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
          const QColor p = image.pixelColor(x, y);
          n += warm ? (p.red() > 100 && p.red() > 2.5 * p.blue())
                    : (p.blue() > 120 && p.blue() > 2.5 * p.red());
        }
      }
      return n;
    };
    const QImage textured = frame("textured"), plain = frame("clay");
    QVERIFY(!textured.isNull() && !plain.isNull());
    const double pixels = textured.width() * textured.height();
    const QString counts = QString("orange %1 / %2, blue %3 / %4 of %5 pixels (textured / clay)")
                               .arg(count(textured, true))
                               .arg(count(plain, true))
                               .arg(count(textured, false))
                               .arg(count(plain, false))
                               .arg(pixels);
    qInfo("%s", qPrintable(counts));
    QVERIFY2(count(textured, true) > pixels * 0.01 && count(textured, false) > pixels * 0.005,
             qPrintable(counts));
    // Clay's shaded root colour comes near the orange in places; nothing near the blue.
    QVERIFY2(count(plain, true) * 4 < count(textured, true) && count(plain, false) < pixels * 0.0002,
             qPrintable(counts));
  }

  // The loop becomes an MP4 and a GIF: `make run` and `make test` install ffmpeg (issue 28: the
  // README's two commands install what every documented feature needs).
  void aVideoIsEncodedWhenFfmpegIsThere() {
    QVERIFY2(!QStandardPaths::findExecutable("ffmpeg").isEmpty(), "ffmpeg is not installed: run make deps");
    QString err;
    QCOMPARE(cli({"render", dir_.filePath("a.polyp"), "-o", dir_.filePath("loop.mp4"), "--frames", "0:9",
                  "--size", "160x120"},
                 &err),
             0);
    QVERIFY2(QFileInfo(dir_.filePath("loop.mp4")).size() > 1000, qPrintable(err));
    QCOMPARE(cli({"render", dir_.filePath("a.polyp"), "-o", dir_.filePath("loop.gif"), "--frames", "0:4",
                  "--size", "160x120"}),
             0);
    QVERIFY(QFileInfo(dir_.filePath("loop.gif")).size() > 1000);
    QVERIFY(!QDir(dir_.filePath(".loop.frames")).exists());  // the frames were cleaned up
  }

  void aVideoNeedsFfmpeg() {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("PATH", dir_.path());  // nothing on it: ffmpeg cannot be found
    QString err;
    QVERIFY(cli({"render", dir_.filePath("a.polyp"), "-o", dir_.filePath("nope.mp4"), "--frames", "0:1"},
                &err, env) != 0);
    QVERIFY2(err.contains("ffmpeg is not installed"), qPrintable(err));
    QVERIFY(!QFile::exists(dir_.filePath("nope.mp4")));
  }
};

QTEST_GUILESS_MAIN(RenderTest)
#include "render_test.moc"
