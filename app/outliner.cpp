#include "outliner.h"

#include <QHeaderView>
#include <QTreeWidget>
#include <QUndoStack>
#include <QVBoxLayout>

#include "commands.h"
#include "document.h"
#include "viewport.h"

namespace polyp::app {

namespace {
constexpr int kCreatureRole = Qt::UserRole;
constexpr int kPartRole = Qt::UserRole + 1;
}  // namespace

Outliner::Outliner(Document* document, Viewport* viewport, QWidget* parent)
    : QWidget(parent), document_(document), viewport_(viewport), tree_(new QTreeWidget(this)) {
  setObjectName("outliner");
  tree_->setObjectName("outlinerTree");
  tree_->setColumnCount(2);
  tree_->setIndentation(12);
  tree_->setHeaderLabels({tr("Part"), tr("Shown")});
  tree_->header()->setStretchLastSection(false);
  tree_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
  tree_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  tree_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
  tree_->setToolTip(
      tr("The part hierarchy: pick parts to select them, double-click to rename, untick to hide"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(tree_);
  connect(document_, &Document::sceneReset, this, &Outliner::rebuild);
  connect(document_, &Document::creatureChanged, this, &Outliner::rebuild);
  connect(document_, &Document::motionChanged, this, &Outliner::rebuild);
  connect(document_, &Document::selectionChanged, this, &Outliner::showSelection);
  connect(tree_, &QTreeWidget::itemSelectionChanged, this, &Outliner::onPicked);
  connect(tree_, &QTreeWidget::itemChanged, this, &Outliner::onChanged);
  connect(viewport_, &Viewport::partsHiddenChanged, this, [this](int creature) {
    updating_ = true;  // hidden here or elsewhere (a group): every box follows
    for (QTreeWidgetItemIterator it(tree_); *it; ++it) {
      const int part = (*it)->data(0, kPartRole).toInt();
      if (part >= 0 && (*it)->data(0, kCreatureRole).toInt() == creature)
        (*it)->setCheckState(1, viewport_->partHidden(creature, part) ? Qt::Unchecked : Qt::Checked);
    }
    updating_ = false;
  });
  rebuild();
}

QTreeWidgetItem* Outliner::itemOf(int creature, int part) const {
  for (QTreeWidgetItemIterator it(tree_); *it; ++it) {
    if ((*it)->data(0, kCreatureRole).toInt() == creature && (*it)->data(0, kPartRole).toInt() == part)
      return *it;
  }
  return nullptr;
}

void Outliner::rebuild() {
  updating_ = true;
  tree_->clear();
  const anim::Scene& scene = document_->scene();
  for (std::size_t c = 0; c < scene.creatures.size(); ++c) {
    const anim::Creature& creature = scene.creatures[c];
    auto* top = new QTreeWidgetItem(tree_, {QString::fromStdString(creature.name)});
    top->setData(0, kCreatureRole, static_cast<int>(c));
    top->setData(0, kPartRole, -1);
    top->setFlags(Qt::ItemIsEnabled);
    std::vector<QTreeWidgetItem*> items(creature.parts.size(), nullptr);
    for (std::size_t i = 0; i < creature.parts.size(); ++i) {  // parents come first
      const anim::Part& p = creature.parts[i];
      QTreeWidgetItem* parent = p.parent < 0 ? top : items[static_cast<std::size_t>(p.parent)];
      auto* item = new QTreeWidgetItem(parent, {QString::fromStdString(p.name)});
      item->setData(0, kCreatureRole, static_cast<int>(c));
      item->setData(0, kPartRole, static_cast<int>(i));
      item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsEditable | Qt::ItemIsUserCheckable);
      item->setCheckState(
          1, viewport_->partHidden(static_cast<int>(c), static_cast<int>(i)) ? Qt::Unchecked : Qt::Checked);
      QStringList moves;  // what moves it, layer by layer
      for (const anim::MotionLayer& layer : p.layers) moves << QString::fromStdString(layer.info().kind);
      item->setToolTip(0, tr("%1 joints%2%3")
                              .arg(p.jointCount())
                              .arg(moves.isEmpty() ? QString() : tr(", moves: %1").arg(moves.join(", ")))
                              .arg(p.rigid ? tr(", rigid") : QString()));
      items[i] = item;
    }
  }
  tree_->expandAll();
  updating_ = false;
  showSelection();
}

void Outliner::showSelection() {
  updating_ = true;
  const Selection& s = document_->selection();
  for (QTreeWidgetItemIterator it(tree_); *it; ++it) {
    const int part = (*it)->data(0, kPartRole).toInt();
    (*it)->setSelected(part >= 0 && (*it)->data(0, kCreatureRole).toInt() == s.creature && s.contains(part));
  }
  updating_ = false;
}

void Outliner::onPicked() {
  if (updating_) return;
  Selection s;
  s.creature = -1;
  for (QTreeWidgetItem* item : tree_->selectedItems()) {
    const int c = item->data(0, kCreatureRole).toInt(), part = item->data(0, kPartRole).toInt();
    if (part < 0) continue;
    if (s.creature < 0) s.creature = c;
    if (c != s.creature) continue;  // one creature at a time
    s.parts.push_back(part);
  }
  if (s.creature < 0) s.creature = 0;
  std::sort(s.parts.begin(), s.parts.end());
  s.parts.erase(std::unique(s.parts.begin(), s.parts.end()), s.parts.end());
  if (QTreeWidgetItem* current = tree_->currentItem(); current && current->isSelected())
    s.active = current->data(0, kPartRole).toInt();
  if (!s.contains(s.active)) s.active = s.parts.empty() ? -1 : s.parts.front();
  document_->setSelection(s);
}

void Outliner::onChanged(QTreeWidgetItem* item, int column) {
  if (updating_) return;
  const int c = item->data(0, kCreatureRole).toInt(), part = item->data(0, kPartRole).toInt();
  if (part < 0) return;
  if (column == 1) {
    viewport_->setPartHidden(c, part, item->checkState(1) != Qt::Checked);
    return;
  }
  const anim::Creature& creature = document_->scene().creatures.at(static_cast<std::size_t>(c));
  const std::string name = item->text(0).trimmed().toStdString();
  const std::string old = creature.parts.at(static_cast<std::size_t>(part)).name;
  if (name == old) return;
  if (name.empty() || creature.findPart(name) >= 0) {
    emit statusMessage(name.empty()
                           ? tr("A part needs a name")
                           : tr("Another part is already called %1").arg(QString::fromStdString(name)));
    updating_ = true;
    item->setText(0, QString::fromStdString(old));
    updating_ = false;
    return;
  }
  anim::Creature renamed = creature;
  renamed.parts[static_cast<std::size_t>(part)].name = name;
  document_->undoStack()->push(new SetCreatureCommand(
      document_, c, std::move(renamed),
      tr("Rename %1 to %2").arg(QString::fromStdString(old), QString::fromStdString(name))));
}

}  // namespace polyp::app
