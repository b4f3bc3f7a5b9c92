#pragma once

// A word-wrapped, selectable text label for a dock. A dock does not ask its widget for the
// height at its width, so a plain word-wrapped QLabel is given the height of its unwrapped
// text and cuts off the lines that wrapping adds; this label makes that height its minimum.

#include <QLabel>

namespace rbpf::gui {

class WrappingLabel : public QLabel {
    Q_OBJECT
   public:
    explicit WrappingLabel(QWidget* parent = nullptr);
    /// Hides QLabel::setText: the new text's wrapped height becomes the minimum height.
    void setText(const QString& text);

   protected:
    void resizeEvent(QResizeEvent* event) override;

   private:
    void fitHeight();
};

}  // namespace rbpf::gui
