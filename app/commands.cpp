#include "commands.h"

namespace polyp::app {

SetMotionCommand::SetMotionCommand(Document* document, int creature, int part,
                                   std::optional<anim::Motion> motion)
    : document_(document),
      creature_(creature),
      part_(part),
      before_(document->scene().creatures.at(creature).parts.at(part).motion),
      after_(std::move(motion)) {
  const QString name = QString::fromStdString(document->scene().creatures[creature].parts[part].name);
  setText(after_ ? QObject::tr("Draw motion on %1").arg(name) : QObject::tr("Clear motion of %1").arg(name));
}

void SetMotionCommand::redo() {
  document_->setMotion(creature_, part_, after_);
}
void SetMotionCommand::undo() {
  document_->setMotion(creature_, part_, before_);
}

}  // namespace polyp::app
