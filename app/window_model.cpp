// The Model mode's tools: the paint brush, outlines, mirror painting, rigging the painted shape,
// and editing it after it is rigged and animated (each edit rigs again, keeping the motions).

#include <QAction>
#include <QDoubleSpinBox>
#include <QSpinBox>
#include <QStatusBar>
#include <QToolBar>
#include <cmath>

#include "commands.h"
#include "main_window.h"
#include "polyp/model/shape/paint.h"
#include "rig_job.h"
#include "viewport.h"

namespace polyp::app {

QToolBar* MainWindow::buildModelBar() {
  QToolBar* bar = new QToolBar(tr("Model"), this);
  bar->setObjectName("modelToolBar");
  addToolBar(Qt::TopToolBarArea, bar);
  QAction* paint = bar->addAction(tr("Paint"));
  paint->setObjectName("paintTool");
  paint->setCheckable(true);
  paint->setShortcut(Qt::Key_B);
  paint->setToolTip(
      tr("Paint a shape (B): drag to paint a round part in the view plane; start on the shape to "
         "grow from it; turn the view and paint more"));
  connect(paint, &QAction::toggled, this,
          [this](bool on) { viewport_->setTool(on ? Viewport::Tool::Paint : Viewport::Tool::Draw); });
  connect(viewport_, &Viewport::toolChanged, paint, [paint](Viewport::Tool tool) {
    const QSignalBlocker block(paint);
    paint->setChecked(tool == Viewport::Tool::Paint);
  });
  auto* width = new QDoubleSpinBox(bar);
  width->setObjectName("brushWidth");
  width->setRange(0.5, 500.0);
  width->setValue(viewport_->brushWidth());
  width->setPrefix(tr("brush "));
  width->setToolTip(tr("Brush width: the diameter of the part a stroke paints"));
  connect(width, &QDoubleSpinBox::valueChanged, this, [this](double w) { viewport_->setBrushWidth(w); });
  bar->addWidget(width);
  auto* taper = new QSpinBox(bar);
  taper->setObjectName("brushTaper");
  taper->setRange(5, 100);
  taper->setValue(static_cast<int>(std::lround(viewport_->brushTaper() * 100.0)));
  taper->setPrefix(tr("end "));
  taper->setSuffix(tr("%"));
  taper->setToolTip(
      tr("Taper: the brush's width at the end of a stroke, as a share of its width at the start "
         "(a pen's pressure narrows it too)"));
  connect(taper, &QSpinBox::valueChanged, this,
          [this](int percent) { viewport_->setBrushTaper(percent / 100.0); });
  bar->addWidget(taper);
  QAction* outline = bar->addAction(tr("Outline"));
  outline->setObjectName("paintOutline");
  outline->setCheckable(true);
  outline->setShortcut(Qt::Key_O);
  outline->setToolTip(
      tr("Paint outlines (O): each drag draws a closed loop and the region inside it becomes a round "
         "part, thickest where the region is widest"));
  connect(outline, &QAction::toggled, this, [this](bool on) {
    viewport_->setPaintOutline(on);
    viewport_->setTool(Viewport::Tool::Paint);
  });
  QAction* rig = bar->addAction(tr("Rig"), this, [this] {
    if (document_.scene().painting.empty()) {
      statusBar()->showMessage(tr("Paint a shape first (B), or import a mesh (Ctrl+I)"));
      return;
    }
    viewport_->setTool(Viewport::Tool::Draw);
    rigJob_->startPainted(document_.paintedMesh(), document_.scene().painting);
  });
  rig->setObjectName("rigPainted");
  rig->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
  rig->setToolTip(tr("Split the painted shape into parts with skeletons and skin it (Ctrl+R)"));
  QAction* mirror = bar->addAction(tr("Mirror"));
  mirror->setObjectName("paintMirror");
  mirror->setCheckable(true);
  mirror->setShortcut(Qt::SHIFT | Qt::Key_M);
  mirror->setToolTip(
      tr("Mirror painting (Shift+M): each stroke is painted with its mirror image across the plane x = 0 "
         "(two parts)"));
  QAction* remove = bar->addAction(tr("Remove Stroke"), this, [this] { removeSelectedStroke(); });
  remove->setObjectName("removeStroke");
  remove->setShortcut(Qt::SHIFT | Qt::Key_Delete);
  remove->setToolTip(
      tr("Remove the stroke of the selected part (Shift+Del): the shape and the rig are rebuilt, every other "
         "part keeps its motion"));
  connect(viewport_, &Viewport::painted, this, [this, mirror](const anim::PaintStroke& stroke) {
    std::vector<anim::PaintStroke> next = document_.scene().painting;
    next.push_back(stroke);
    if (mirror->isChecked()) next.push_back(model::mirroredStroke(stroke));
    editPainting(std::move(next), stroke.outline ? tr("Paint outline") : tr("Paint stroke"));
  });
  return bar;
}

void MainWindow::editPainting(std::vector<anim::PaintStroke> next, const QString& what) {
  model::numberStrokes(next);
  model::TriangleMesh shape;
  try {
    shape = model::paintedShape(next);  // a stroke that cannot make a shape changes nothing
  } catch (const anim::Error& e) {
    strokeRefused(QString::fromStdString(e.what()));
    return;
  }
  if (!document_.rigFollowsPainting()) {
    document_.undoStack()->push(new SetPaintingCommand(&document_, std::move(next), std::move(shape), what));
    statusBar()->showMessage(
        tr("%1 strokes painted: paint more, or Rig (Ctrl+R)").arg(document_.scene().painting.size()));
    return;
  }
  // Rigged and maybe animated: rig again off the GUI thread; the edit lands as one undo step.
  repaintWhat_ = what;
  repaintShape_ = shape;
  if (!rigJob_->startRepaint(document_.scene().creatures[0], shape, next))
    statusBar()->showMessage(tr("Still rigging: paint again when it is done"));
}

void MainWindow::repainted(const anim::Scene& scene, const QStringList& notes) {
  document_.undoStack()->push(new RepaintCommand(&document_, scene.painting, std::move(repaintShape_),
                                                 scene.creatures.front(), repaintWhat_));
  statusBar()->showMessage(tr("%1: rigged again, %2 parts%3")
                               .arg(repaintWhat_)
                               .arg(scene.creatures.front().parts.size())
                               .arg(notes.isEmpty() ? QString() : " — " + notes.join("; ")));
}

void MainWindow::removeSelectedStroke() {
  const anim::Scene& scene = document_.scene();
  const Selection& selection = document_.selection();
  if (!document_.rigFollowsPainting() || selection.creature != 0 || selection.active < 0) {
    statusBar()->showMessage(tr("Select a part of a painted creature to remove its stroke"));
    return;
  }
  const int id = scene.creatures[0].parts[static_cast<std::size_t>(selection.active)].paintStroke;
  std::vector<anim::PaintStroke> next;
  for (const auto& s : scene.painting)
    if (s.id != id) next.push_back(s);
  if (next.empty() || next.size() == scene.painting.size()) {
    statusBar()->showMessage(tr("That stroke is the only one: nothing would be left"));
    return;
  }
  editPainting(std::move(next), tr("Remove stroke"));
}

}  // namespace polyp::app
