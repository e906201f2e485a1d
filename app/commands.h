#pragma once
// Undoable edits of the document (every edit is a QUndoCommand).

#include <QUndoCommand>
#include <optional>

#include "document.h"
#include "polyp/anim/tools.h"

namespace polyp::app {

/// Changes what moves some parts of one creature — their motion layers: a stroke, a fix, a tool
/// (paste, orientation, timing), Clear Motion — as one undo step. Commands of the same
/// non-negative drag session on the same parts merge, so a whole drag is one step.
class SetMotionsCommand : public QUndoCommand {
 public:
  SetMotionsCommand(Document* document, int creature, anim::MotionChanges after, const QString& text,
                    int dragSession = -1);
  void redo() override { document_->setLayers(creature_, after_); }
  void undo() override { document_->setLayers(creature_, before_); }
  int id() const override { return session_ >= 0 ? 2 : -1; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  Document* document_;
  int creature_;
  anim::MotionChanges before_, after_;
  int session_;
};

/// What now moves one part: its new layers.
inline SetMotionsCommand* layersCommand(Document* document, int creature, int part, anim::MotionStack layers,
                                        const QString& text) {
  return new SetMotionsCommand(document, creature, {{part, std::move(layers)}}, text);
}

/// Gives a part its own drawn motion (its other layers stay), or, with none, takes it away.
SetMotionsCommand* ownMotionCommand(Document* document, int creature, int part,
                                    std::optional<anim::Motion> motion);

}  // namespace polyp::app

namespace polyp::app {

/// Changes the secondary-motion settings of a part (part ≥ 0) or of the scene (part = -1).
/// Consecutive changes of the same target merge, so a slider drag is one undo step.
class SetSecondaryCommand : public QUndoCommand {
 public:
  SetSecondaryCommand(Document* document, int creature, int part, const anim::SecondarySettings& settings);
  SetSecondaryCommand(Document* document, const anim::SceneSecondary& settings);
  void redo() override;
  void undo() override;
  int id() const override { return 1; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  Document* document_;
  int creature_ = 0;
  int part_ = -1;
  anim::SecondarySettings partBefore_, partAfter_;
  anim::SceneSecondary sceneBefore_, sceneAfter_;
};

}  // namespace polyp::app

namespace polyp::app {

/// Sets the scene loop: every cycle is retimed to repeat a whole number of times within it.
class SetLoopCommand : public QUndoCommand {
 public:
  SetLoopCommand(Document* document, double seconds)
      : document_(document), before_(document->scene().loopLength), after_(seconds) {
    setText(seconds > 0.0 ? QObject::tr("Scene loop of %1 s").arg(seconds) : QObject::tr("No scene loop"));
  }
  void redo() override { document_->setLoopLength(after_); }
  void undo() override { document_->setLoopLength(before_); }

 private:
  Document* document_;
  double before_, after_;
};

}  // namespace polyp::app

namespace polyp::app {

/// Replaces a creature's groups (create, rename, delete, group groups).
class SetGroupsCommand : public QUndoCommand {
 public:
  SetGroupsCommand(Document* document, int creature, std::vector<anim::Group> groups, const QString& text)
      : document_(document),
        creature_(creature),
        before_(document->scene().creatures.at(creature).groups),
        after_(std::move(groups)) {
    setText(text);
  }
  void redo() override { document_->setGroups(creature_, after_); }
  void undo() override { document_->setGroups(creature_, before_); }

 private:
  Document* document_;
  int creature_;
  std::vector<anim::Group> before_, after_;
};

}  // namespace polyp::app

namespace polyp::app {

/// Adds or removes painted strokes (Model mode), with the shape they make, built once by the
/// caller (so a stroke that cannot make a shape is refused before any command exists).
class SetPaintingCommand : public QUndoCommand {
 public:
  SetPaintingCommand(Document* document, std::vector<anim::PaintStroke> strokes, model::TriangleMesh shape,
                     const QString& text)
      : document_(document),
        before_(document->scene().painting),
        after_(std::move(strokes)),
        beforeShape_(document->paintedMesh()),
        afterShape_(std::move(shape)) {
    setText(text);
  }
  void redo() override { document_->setPainting(after_, afterShape_); }
  void undo() override { document_->setPainting(before_, beforeShape_); }

 private:
  Document* document_;
  std::vector<anim::PaintStroke> before_, after_;
  model::TriangleMesh beforeShape_, afterShape_;
};

}  // namespace polyp::app

namespace polyp::app {

/// Replaces a creature by a corrected one (split, merge): undo puts the old one back.
class SetCreatureCommand : public QUndoCommand {
 public:
  SetCreatureCommand(Document* document, int creature, anim::Creature after, const QString& text)
      : document_(document),
        creature_(creature),
        before_(document->scene().creatures.at(creature)),
        after_(std::move(after)) {
    setText(text);
  }
  void redo() override { document_->setCreature(creature_, after_); }
  void undo() override { document_->setCreature(creature_, before_); }

 private:
  Document* document_;
  int creature_;
  anim::Creature before_, after_;
};

/// Every creature replaced (Rig of the painting: the painted shape becomes a creature), one step:
/// undo gives back the painting alone.
class SetCreaturesCommand : public QUndoCommand {
 public:
  SetCreaturesCommand(Document* document, std::vector<anim::Creature> after, const QString& text)
      : document_(document), before_(document->scene().creatures), after_(std::move(after)) {
    setText(text);
  }
  void redo() override { document_->setCreatures(after_); }
  void undo() override { document_->setCreatures(before_); }

 private:
  Document* document_;
  std::vector<anim::Creature> before_, after_;
};

/// A painted creature after an edit of its painting (a stroke added, removed or repainted): the
/// painting, its shape and the creature rigged again, as one step.
class RepaintCommand : public QUndoCommand {
 public:
  RepaintCommand(Document* document, std::vector<anim::PaintStroke> strokes, model::TriangleMesh shape,
                 anim::Creature creature, const QString& text)
      : painting_(document, std::move(strokes), std::move(shape), text),
        creature_(document, 0, std::move(creature), text) {
    setText(text);
  }
  void redo() override {
    painting_.redo();
    creature_.redo();
  }
  void undo() override {
    creature_.undo();
    painting_.undo();
  }

 private:
  SetPaintingCommand painting_;
  SetCreatureCommand creature_;
};

/// Marks a part rigid or flexible again (Rig menu, Properties).
SetCreatureCommand* rigidCommand(Document* document, int creature, int part, bool rigid);

}  // namespace polyp::app
