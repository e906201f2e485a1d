#pragma once
// The Rig menu (issue 6): corrections of an automatic rig — split a part at the picked joint,
// merge a part into the parent it continues, re-root, toggle rigid — each one undo step; what
// cannot be done is said in the status bar and changes nothing.

#include <QObject>
#include <QString>
#include <functional>

#include "polyp/anim/creature.h"

class QMenuBar;

namespace polyp::app {

class Document;
class Viewport;

class RigMenu : public QObject {
  Q_OBJECT
 public:
  RigMenu(Document* document, Viewport* viewport, QObject* parent = nullptr);
  /// Adds the Rig menu to the bar.
  void build(QMenuBar* bar);

 signals:
  void statusMessage(const QString& text);

 private:
  /// Replaces creature `c` with `edit(it)` as one undo step named `text`; an anim::Error from
  /// `edit` is shown after `refused` and nothing changes. Returns success.
  /// A rig edit: the corrected creature, with what could not follow it noted.
  using Edit = std::function<anim::Creature(const anim::Creature&, std::vector<std::string>*)>;
  bool correct(int c, const Edit& edit, const QString& text, const QString& refused);
  /// The active part (selection), or -1 after asking for one with `hint`.
  int activePart(const QString& hint);

  Document* document_;
  Viewport* viewport_;
};

}  // namespace polyp::app
