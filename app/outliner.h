#pragma once
// The Outliner dock (issue 8): the part hierarchy of every creature as a tree (body → tentacles →
// hairs). Picking items selects those parts (shift/ctrl in the tree as usual); double-click
// renames a part (undoable; names stay unique); the eye column shows or hides a part's surface.

#include <QWidget>

class QTreeWidget;
class QTreeWidgetItem;

namespace polyp::app {

class Document;
class Viewport;

class Outliner : public QWidget {
  Q_OBJECT
 public:
  Outliner(Document* document, Viewport* viewport, QWidget* parent = nullptr);
  QTreeWidget* tree() const { return tree_; }
  /// The item of a part, or null.
  QTreeWidgetItem* itemOf(int creature, int part) const;

 signals:
  void statusMessage(const QString& text);

 private:
  void rebuild();
  void showSelection();
  void onPicked();
  void onChanged(QTreeWidgetItem* item, int column);

  Document* document_;
  Viewport* viewport_;
  QTreeWidget* tree_;
  bool updating_ = false;
};

}  // namespace polyp::app
