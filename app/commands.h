#pragma once
// Undoable edits of the document (every edit is a QUndoCommand).

#include <QUndoCommand>
#include <optional>

#include "document.h"

namespace polyp::app {

/// Gives a part a new motion (a drawn stroke), or clears it.
class SetMotionCommand : public QUndoCommand {
 public:
  SetMotionCommand(Document* document, int creature, int part, std::optional<anim::Motion> motion);
  void redo() override;
  void undo() override;

 private:
  Document* document_;
  int creature_;
  int part_;
  std::optional<anim::Motion> before_;
  std::optional<anim::Motion> after_;
};

}  // namespace polyp::app
