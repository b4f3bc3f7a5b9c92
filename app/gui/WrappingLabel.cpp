#include "WrappingLabel.h"

namespace rbpf::gui {

WrappingLabel::WrappingLabel(QWidget* parent) : QLabel(parent) {
    setWordWrap(true);
    setAlignment(Qt::AlignTop | Qt::AlignLeft);
    setTextInteractionFlags(Qt::TextSelectableByMouse);
}

void WrappingLabel::setText(const QString& text) {
    QLabel::setText(text);
    fitHeight();
}

void WrappingLabel::resizeEvent(QResizeEvent* event) {
    QLabel::resizeEvent(event);
    fitHeight();  // narrower: more lines; the same width gives the same height, so this settles
}

void WrappingLabel::fitHeight() {
    if (width() > 0) setMinimumHeight(heightForWidth(width()));
}

}  // namespace rbpf::gui
