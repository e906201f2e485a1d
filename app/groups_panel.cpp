#include "groups_panel.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "commands.h"
#include "polyp/anim/groups.h"
#include "viewport.h"

namespace polyp::app {

namespace {
constexpr int kGroupRole = Qt::UserRole;     // group index, or -1 for a part row
constexpr int kPartRole = Qt::UserRole + 1;  // part index of a part row
constexpr int kMaxDepth = 16;                // groups are acyclic; this only bounds the tree
}  // namespace

GroupsPanel::GroupsPanel(Document* document, QWidget* parent) : QWidget(parent), document_(document) {
  setObjectName("groupsPanel");
  tree_ = new QTreeWidget(this);
  tree_->setObjectName("groupsTree");
  tree_->setHeaderHidden(true);
  tree_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  tree_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
  tree_->setToolTip(
      tr("Pick a group to select its members; double-click to rename. Tools treat a group of "
         "groups per sub-group."));
  group_ = new QPushButton(tr("&Group"), this);
  group_->setObjectName("groupButton");
  group_->setToolTip(
      tr("Group the selected parts (Ctrl+G), or the groups picked here into a group of groups"));
  delete_ = new QPushButton(tr("Delete"), this);
  delete_->setObjectName("deleteGroupButton");
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(group_);
  buttons->addWidget(delete_);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(tree_);
  layout->addLayout(buttons);

  connect(group_, &QPushButton::clicked, this, [this] { (void)groupSelection(); });
  connect(delete_, &QPushButton::clicked, this, &GroupsPanel::deletePicked);
  connect(tree_, &QTreeWidget::itemSelectionChanged, this, &GroupsPanel::onPicked);
  connect(tree_, &QTreeWidget::itemChanged, this, &GroupsPanel::onRenamed);
  connect(document_, &Document::groupsChanged, this, &GroupsPanel::rebuild);
  connect(document_, &Document::sceneReset, this, &GroupsPanel::rebuild);
  connect(document_, &Document::creatureChanged, this, &GroupsPanel::rebuild);
  connect(document_, &Document::selectionChanged, this, [this] {
    if (!picking_ && document_->selection().group < 0) {
      const QSignalBlocker block(tree_);
      tree_->clearSelection();
    }
  });
  rebuild();
}

QTreeWidgetItem* GroupsPanel::addGroupItem(QTreeWidgetItem* parent, int g, int depth) {
  const auto& c = document_->scene().creatures[document_->selection().creature];
  const anim::Group& group = c.groups[g];
  auto* item = parent ? new QTreeWidgetItem(parent) : new QTreeWidgetItem(tree_);
  item->setText(0, QString::fromStdString(group.name));
  item->setData(0, kGroupRole, g);
  item->setFlags(item->flags() | Qt::ItemIsEditable |
                 (viewport_ ? Qt::ItemIsUserCheckable : Qt::NoItemFlags));
  if (viewport_) item->setCheckState(0, Qt::Checked);
  item->setToolTip(0, tr("%1 parts").arg(anim::groupMembers(c, g).size()));
  if (depth >= kMaxDepth) return item;
  for (const int sub : group.groups) addGroupItem(item, sub, depth + 1);
  for (const int p : group.parts) {
    auto* part = new QTreeWidgetItem(item);
    part->setText(0, QString::fromStdString(c.parts[p].name));
    part->setData(0, kGroupRole, -1);
    part->setData(0, kPartRole, p);
    part->setForeground(0, palette().color(QPalette::PlaceholderText));
  }
  return item;
}

void GroupsPanel::setViewport(Viewport* viewport) {
  viewport_ = viewport;
  connect(viewport_, &Viewport::partsHiddenChanged, this, &GroupsPanel::showVisibility);
  rebuild();
}

void GroupsPanel::showVisibility() {
  if (!viewport_ || document_->scene().creatures.empty()) return;
  const int creature = document_->selection().creature;
  const auto& c = document_->scene().creatures[static_cast<std::size_t>(creature)];
  const QSignalBlocker block(tree_);
  for (QTreeWidgetItemIterator it(tree_); *it; ++it) {
    const int g = (*it)->data(0, kGroupRole).toInt();
    if (g < 0) continue;
    bool shown = true;
    for (const int p : anim::groupMembers(c, g)) shown = shown && !viewport_->partHidden(creature, p);
    (*it)->setCheckState(0, shown ? Qt::Checked : Qt::Unchecked);
  }
}

void GroupsPanel::rebuild() {
  const QSignalBlocker block(tree_);
  tree_->clear();
  if (document_->scene().creatures.empty()) return;
  const auto& c = document_->scene().creatures[document_->selection().creature];
  // Top level: groups no other group holds.
  std::vector<bool> held(c.groups.size(), false);
  for (const auto& g : c.groups) {
    for (const int sub : g.groups) held[sub] = true;
  }
  for (int g = 0; g < static_cast<int>(c.groups.size()); ++g) {
    if (!held[g]) addGroupItem(nullptr, g, 0);
  }
  tree_->expandAll();
  showVisibility();
}

std::vector<int> GroupsPanel::pickedGroups() const {
  std::vector<int> out;
  for (const auto* item : tree_->selectedItems()) {
    const int g = item->data(0, kGroupRole).toInt();
    if (g >= 0 && std::find(out.begin(), out.end(), g) == out.end()) out.push_back(g);
  }
  return out;
}

void GroupsPanel::onPicked() {
  const auto items = tree_->selectedItems();
  if (items.isEmpty()) return;
  const int creature = document_->selection().creature;
  const auto& c = document_->scene().creatures[creature];
  Selection next{creature, {}, -1, -1};
  for (const auto* item : items) {
    const int g = item->data(0, kGroupRole).toInt();
    if (g >= 0) {
      const auto members = anim::groupMembers(c, g);
      next.parts.insert(next.parts.end(), members.begin(), members.end());
    } else {
      next.parts.push_back(item->data(0, kPartRole).toInt());
    }
  }
  const auto groups = pickedGroups();
  if (items.size() == 1 && groups.size() == 1) next.group = groups.front();  // tools act per sub-group
  picking_ = true;
  document_->setSelection(std::move(next));
  picking_ = false;
}

void GroupsPanel::onRenamed(QTreeWidgetItem* item) {
  const int g = item->data(0, kGroupRole).toInt();
  const int creature = document_->selection().creature;
  const auto& c = document_->scene().creatures[creature];
  if (g < 0 || g >= static_cast<int>(c.groups.size())) return;
  const std::string name = item->text(0).trimmed().toStdString();
  if (name == c.groups[g].name) {  // not a rename: the box was ticked or unticked
    if (!viewport_) return;
    viewport_->setPartsHidden(creature, anim::groupMembers(c, g), item->checkState(0) != Qt::Checked);
    showVisibility();  // also when nothing changed: the box goes back to what the members show
    return;
  }
  std::vector<anim::Group> groups = c.groups;
  groups[g].name = name;
  anim::Creature check;
  check.parts = c.parts;
  check.groups = groups;
  try {
    anim::validateGroups(check);
  } catch (const anim::Error& e) {
    emit statusMessage(tr("Not renamed: %1").arg(QString::fromStdString(e.what())));
    const QSignalBlocker block(tree_);
    item->setText(0, QString::fromStdString(c.groups[g].name));
    return;
  }
  document_->undoStack()->push(
      new SetGroupsCommand(document_, creature, std::move(groups),
                           tr("Rename group %1 to %2")
                               .arg(QString::fromStdString(c.groups[g].name), QString::fromStdString(name))));
}

int GroupsPanel::groupSelection() {
  const Selection& s = document_->selection();
  if (document_->scene().creatures.empty()) return -1;
  const auto& c = document_->scene().creatures[s.creature];
  anim::Group group;
  const auto picked = pickedGroups();
  if (picked.size() >= 2) {
    group.groups = picked;  // a group of groups
  } else if (!s.parts.empty()) {
    group.parts = s.parts;
  } else {
    emit statusMessage(tr("Select parts to group (or pick two groups in the list)"));
    return -1;
  }
  for (int n = static_cast<int>(c.groups.size());; ++n) {
    group.name = "group_" + std::to_string(n);
    if (c.findGroup(group.name) < 0) break;
  }
  try {
    const QString text = tr("Create %1").arg(QString::fromStdString(group.name));
    auto groups = anim::withGroup(c, group);
    document_->undoStack()->push(new SetGroupsCommand(document_, s.creature, std::move(groups), text));
    emit statusMessage(text + tr(" — double-click it to rename"));
    return document_->scene().creatures[s.creature].findGroup(group.name);
  } catch (const anim::Error& e) {
    emit statusMessage(tr("No group made: %1").arg(QString::fromStdString(e.what())));
    return -1;
  }
}

void GroupsPanel::deletePicked() {
  auto picked = pickedGroups();
  if (picked.empty()) return;
  const int creature = document_->selection().creature;
  anim::Creature work;
  work.parts = document_->scene().creatures[creature].parts;
  work.groups = document_->scene().creatures[creature].groups;
  std::sort(picked.rbegin(), picked.rend());  // highest first: the lower indices stay valid
  for (const int g : picked) work.groups = anim::withoutGroup(work, g);
  Selection s = document_->selection();
  s.group = -1;
  document_->setSelection(s);
  document_->undoStack()->push(new SetGroupsCommand(document_, creature, std::move(work.groups),
                                                    tr("Delete %1 groups").arg(picked.size())));
}

void GroupsPanel::pickGroup(int g) {
  std::function<QTreeWidgetItem*(QTreeWidgetItem*)> find = [&](QTreeWidgetItem* item) -> QTreeWidgetItem* {
    if (item->data(0, kGroupRole).toInt() == g) return item;
    for (int k = 0; k < item->childCount(); ++k) {
      if (auto* found = find(item->child(k))) return found;
    }
    return nullptr;
  };
  for (int k = 0; k < tree_->topLevelItemCount(); ++k) {
    if (auto* item = find(tree_->topLevelItem(k))) {
      tree_->clearSelection();
      item->setSelected(true);
      return;
    }
  }
}

}  // namespace polyp::app
