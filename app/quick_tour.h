#pragma once
// Help → Quick Tour (F1): a few pages, one per step of the workflow, each switching the window
// to the mode it talks about, so the toolbar it describes is the one on screen. Not modal: the
// user can try each step with the tour open.

#include <QDialog>
#include <functional>
#include <vector>

class QLabel;
class QPushButton;

namespace polyp::app {

class QuickTour : public QDialog {
  Q_OBJECT
 public:
  struct Page {
    QString title, text;
    std::function<void()> enter;  ///< e.g. switch to the page's mode
  };
  QuickTour(std::vector<Page> pages, QWidget* parent = nullptr);
  int page() const { return page_; }
  int pageCount() const { return static_cast<int>(pages_.size()); }
  void showPage(int index);

 private:
  std::vector<Page> pages_;
  int page_ = 0;
  QLabel* title_;
  QLabel* text_;
  QPushButton* back_;
  QPushButton* next_;
};

}  // namespace polyp::app
