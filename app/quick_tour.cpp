#include "quick_tour.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace polyp::app {

QuickTour::QuickTour(std::vector<Page> pages, QWidget* parent) : QDialog(parent), pages_(std::move(pages)) {
  setObjectName("quickTour");
  setWindowTitle(tr("Quick Tour"));
  setModal(false);
  auto* layout = new QVBoxLayout(this);
  title_ = new QLabel(this);
  title_->setObjectName("tourTitle");
  text_ = new QLabel(this);
  text_->setObjectName("tourText");
  text_->setWordWrap(true);
  text_->setMinimumWidth(420);
  layout->addWidget(title_);
  layout->addWidget(text_, 1);
  auto* buttons = new QHBoxLayout;
  back_ = new QPushButton(tr("&Back"), this);
  next_ = new QPushButton(tr("&Next"), this);
  next_->setObjectName("tourNext");
  next_->setDefault(true);
  auto* close = new QPushButton(tr("&Close"), this);
  buttons->addWidget(back_);
  buttons->addStretch(1);
  buttons->addWidget(next_);
  buttons->addWidget(close);
  layout->addLayout(buttons);
  connect(back_, &QPushButton::clicked, this, [this] { showPage(page_ - 1); });
  connect(next_, &QPushButton::clicked, this, [this] {
    if (page_ + 1 < pageCount())
      showPage(page_ + 1);
    else
      accept();
  });
  connect(close, &QPushButton::clicked, this, &QDialog::reject);
  showPage(0);
}

void QuickTour::showPage(int index) {
  if (pages_.empty()) return;
  page_ = std::clamp(index, 0, pageCount() - 1);
  const Page& p = pages_[static_cast<std::size_t>(page_)];
  title_->setText(tr("<h3>%1 <small>(%2 of %3)</small></h3>").arg(p.title).arg(page_ + 1).arg(pageCount()));
  text_->setText(p.text);
  back_->setEnabled(page_ > 0);
  next_->setText(page_ + 1 < pageCount() ? tr("&Next") : tr("&Done"));
  if (p.enter) p.enter();
}

}  // namespace polyp::app
