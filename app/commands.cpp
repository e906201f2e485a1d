#include "commands.h"

#include "polyp/anim/motion/drawn.h"

namespace polyp::app {

SetMotionsCommand::SetMotionsCommand(Document* document, int creature, anim::MotionChanges after,
                                     const QString& text, int dragSession)
    : document_(document), creature_(creature), after_(std::move(after)), session_(dragSession) {
  const auto& parts = document->scene().creatures.at(creature).parts;
  for (const auto& change : after_) before_.emplace_back(change.first, parts.at(change.first).layers);
  setText(text);
}

bool SetMotionsCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = static_cast<const SetMotionsCommand*>(other);
  if (o->session_ != session_ || o->creature_ != creature_ || o->after_.size() != after_.size()) return false;
  for (std::size_t i = 0; i < after_.size(); ++i) {
    if (o->after_[i].first != after_[i].first) return false;
  }
  after_ = o->after_;
  return true;
}

SetMotionsCommand* ownMotionCommand(Document* document, int creature, int part,
                                    std::optional<anim::Motion> motion) {
  anim::Part p = document->scene().creatures.at(creature).parts.at(part);
  const QString name = QString::fromStdString(p.name);
  if (motion)
    anim::setOwnMotion(p, std::move(*motion));
  else
    anim::removeOwnMotion(p);
  return layersCommand(
      document, creature, part, std::move(p.layers),
      motion ? QObject::tr("Draw motion on %1").arg(name) : QObject::tr("Clear motion of %1").arg(name));
}

}  // namespace polyp::app

namespace polyp::app {

SetSecondaryCommand::SetSecondaryCommand(Document* document, int creature, int part,
                                         const anim::SecondarySettings& settings)
    : document_(document),
      creature_(creature),
      part_(part),
      partBefore_(document->scene().creatures.at(creature).parts.at(part).secondary),
      partAfter_(settings) {
  setText(QObject::tr("Secondary motion of %1")
              .arg(QString::fromStdString(document->scene().creatures[creature].parts[part].name)));
}

SetSecondaryCommand::SetSecondaryCommand(Document* document, const anim::SceneSecondary& settings)
    : document_(document), sceneBefore_(document->scene().secondary), sceneAfter_(settings) {
  setText(QObject::tr("Scene secondary motion"));
}

void SetSecondaryCommand::redo() {
  if (part_ >= 0)
    document_->setSecondary(creature_, part_, partAfter_);
  else
    document_->setSceneSecondary(sceneAfter_);
}

void SetSecondaryCommand::undo() {
  if (part_ >= 0)
    document_->setSecondary(creature_, part_, partBefore_);
  else
    document_->setSceneSecondary(sceneBefore_);
}

bool SetSecondaryCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = static_cast<const SetSecondaryCommand*>(other);
  if (o->creature_ != creature_ || o->part_ != part_) return false;
  partAfter_ = o->partAfter_;
  sceneAfter_ = o->sceneAfter_;
  return true;
}

}  // namespace polyp::app

namespace polyp::app {

SetCreatureCommand* rigidCommand(Document* document, int creature, int part, bool rigid) {
  anim::Creature changed = document->scene().creatures.at(static_cast<std::size_t>(creature));
  anim::Part& p = changed.parts.at(static_cast<std::size_t>(part));
  const QString name = QString::fromStdString(p.name);
  p.rigid = rigid;
  return new SetCreatureCommand(
      document, creature, std::move(changed),
      (rigid ? QObject::tr("Make %1 rigid") : QObject::tr("Make %1 flexible")).arg(name));
}

}  // namespace polyp::app
