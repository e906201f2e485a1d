#pragma once
// The Groups dock (issue 5): named groups of parts and groups of groups as a tree. Picking a
// group selects its members, so the group tools apply to it (per sub-group for a group of
// groups); groups are made from the selection, renamed in place and deleted — each undoable; a
// group's box shows or hides all its members' surfaces (a view setting, as in the Outliner).

#include <QWidget>

#include "document.h"

class QTreeWidget;
class QTreeWidgetItem;
class QPushButton;

namespace polyp::app {

class Viewport;

class GroupsPanel : public QWidget {
  Q_OBJECT
 public:
  explicit GroupsPanel(Document* document, QWidget* parent = nullptr);

  /// A new group of the selected parts ("group_N"), or of the groups picked in the tree when
  /// there are any; returns its index or -1.
  int groupSelection();
  /// Deletes the groups picked in the tree.
  void deletePicked();
  /// Picks group g in the tree (selecting its members).
  void pickGroup(int g);
  QTreeWidget* tree() const { return tree_; }
  /// The view whose parts the groups' boxes show and hide.
  void setViewport(Viewport* viewport);

 signals:
  void statusMessage(const QString& text);

 private:
  void rebuild();
  void onPicked();
  void onRenamed(QTreeWidgetItem* item);
  /// Ticks each group whose members are all shown.
  void showVisibility();
  std::vector<int> pickedGroups() const;
  QTreeWidgetItem* addGroupItem(QTreeWidgetItem* parent, int g, int depth);

  Document* document_;
  QTreeWidget* tree_;
  QPushButton* group_;
  QPushButton* delete_;
  bool picking_ = false;  ///< the selection is being set from the tree
  Viewport* viewport_ = nullptr;
};

}  // namespace polyp::app
