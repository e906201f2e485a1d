#include "rig_menu.h"

#include <QAction>
#include <QMenu>
#include <QMenuBar>
#include <QUndoStack>

#include "commands.h"
#include "document.h"
#include "polyp/model/rig/rig_edit.h"
#include "viewport.h"

namespace polyp::app {

RigMenu::RigMenu(Document* document, Viewport* viewport, QObject* parent)
    : QObject(parent), document_(document), viewport_(viewport) {}

bool RigMenu::correct(int c, const Edit& edit, const QString& text, const QString& refused) {
  try {
    std::vector<std::string> notes;  // motion layers that could not follow the edit, with why
    anim::Creature corrected = edit(document_->scene().creatures[static_cast<std::size_t>(c)], &notes);
    document_->undoStack()->push(new SetCreatureCommand(document_, c, std::move(corrected), text));
    QStringList said;
    for (const auto& n : notes) said << QString::fromStdString(n);
    emit statusMessage(said.isEmpty() ? text : tr("%1 — %2").arg(text, said.join("; ")));
    return true;
  } catch (const anim::Error& e) {
    emit statusMessage(refused.arg(QString::fromStdString(e.what())));
    return false;
  }
}

int RigMenu::activePart(const QString& hint) {
  if (document_->selection().active < 0) emit statusMessage(hint);
  return document_->selection().active;
}

void RigMenu::build(QMenuBar* bar) {
  QMenu* menu = bar->addMenu(tr("&Rig"));
  const auto name = [this](int c, int part) {
    return QString::fromStdString(document_->scene().creatures[static_cast<std::size_t>(c)].parts[part].name);
  };
  QAction* split = menu->addAction(tr("&Split Part at Picked Joint"), this, [this, name] {
    const Viewport::Pick pick = viewport_->picked();
    if (pick.part < 0) {
      emit statusMessage(tr("Click a joint of the part to split there"));
      return;
    }
    correct(
        pick.creature,
        [&](const anim::Creature& c, auto* notes) {
          return model::splitPart(c, pick.part, pick.joint, notes);
        },
        tr("Split %1 at joint %2").arg(name(pick.creature, pick.part)).arg(pick.joint), tr("Not split: %1"));
  });
  split->setObjectName("splitPart");
  QAction* merge = menu->addAction(tr("&Merge Active Part into Its Parent"), this, [this, name] {
    const int part = activePart(tr("Select the part to merge into its parent"));
    if (part < 0) return;
    const int c = document_->selection().creature;
    correct(
        c,
        [&](const anim::Creature& creature, auto* notes) {
          return model::mergeIntoParent(creature, part, notes);
        },
        tr("Merge %1 into its parent").arg(name(c, part)), tr("Not merged: %1"));
  });
  merge->setObjectName("mergePart");
  QAction* reroot = menu->addAction(tr("Make Active Part the R&oot"), this, [this, name] {
    const int part = activePart(tr("Select the part to make the root"));
    if (part < 0) return;
    const int c = document_->selection().creature;
    correct(
        c,
        [&](const anim::Creature& creature, auto* notes) { return model::rerootAt(creature, part, notes); },
        tr("Make %1 the root").arg(name(c, part)), tr("Root unchanged: %1"));
  });
  reroot->setObjectName("rerootPart");
  reroot->setToolTip(tr("The hierarchy hangs from this part; parts on the way to the old root turn around"));
  QAction* rigid = menu->addAction(tr("Toggle Active Part &Rigid"), this, [this, name] {
    const int part = activePart(tr("Select the part to make rigid (or flexible again)"));
    if (part < 0) return;
    const int c = document_->selection().creature;
    const bool rigidNow = document_->scene().creatures[static_cast<std::size_t>(c)].parts[part].rigid;
    auto* command = rigidCommand(document_, c, part, !rigidNow);
    const QString text = command->text();
    document_->undoStack()->push(command);
    emit statusMessage(text);
  });
  rigid->setObjectName("toggleRigid");
  rigid->setToolTip(tr("A rigid part (a shell, a horn) turns as one piece and never bends"));
}

}  // namespace polyp::app
