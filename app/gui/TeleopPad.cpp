#include "TeleopPad.h"

#include <QAbstractSpinBox>
#include <QApplication>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

namespace rbpf::gui {

namespace {
constexpr int kRenewMs = 100;  // well inside the default 0.5 s dead-man

// The direction a key drives, or 0.
unsigned directionOf(int key) {
    switch (key) {
        case Qt::Key_Up:
        case Qt::Key_W:
            return TeleopPad::Forward;
        case Qt::Key_Down:
        case Qt::Key_S:
            return TeleopPad::Back;
        case Qt::Key_Left:
        case Qt::Key_A:
            return TeleopPad::Left;
        case Qt::Key_Right:
        case Qt::Key_D:
            return TeleopPad::Right;
        default:
            return 0;
    }
}

// Typing into a text or number field is not driving.
bool typingInto(QObject* focus) {
    return qobject_cast<QLineEdit*>(focus) || qobject_cast<QAbstractSpinBox*>(focus) ||
           qobject_cast<QPlainTextEdit*>(focus);
}
}  // namespace

TeleopPad::TeleopPad(QWidget* parent) : QWidget(parent) {
    auto* grid = new QGridLayout;
    grid->addWidget(addButton("teleopForward", QString::fromUtf8("\u25B2"), Forward), 0, 1);
    grid->addWidget(addButton("teleopLeft", QString::fromUtf8("\u25C0"), Left), 1, 0);
    grid->addWidget(addButton("teleopRight", QString::fromUtf8("\u25B6"), Right), 1, 2);
    grid->addWidget(addButton("teleopBack", QString::fromUtf8("\u25BC"), Back), 2, 1);
    auto* stop = new QToolButton(this);
    stop->setObjectName("teleopStop");
    stop->setText(tr("Stop"));
    stop->setMinimumSize(44, 44);
    connect(stop, &QToolButton::clicked, this, [this] {
        keys_ = buttons_ = 0;
        update();
    });
    grid->addWidget(stop, 1, 1);

    linear_ = new QDoubleSpinBox(this);
    linear_->setObjectName("teleopLinear");
    linear_->setSuffix(tr(" m/s"));
    linear_->setDecimals(2);
    linear_->setSingleStep(0.05);
    angular_ = new QDoubleSpinBox(this);
    angular_->setObjectName("teleopAngular");
    angular_->setSuffix(tr(" rad/s"));
    angular_->setDecimals(2);
    angular_->setSingleStep(0.1);
    auto* form = new QFormLayout;
    form->addRow(tr("Speed"), linear_);
    form->addRow(tr("Turn rate"), angular_);

    status_ =
        new QLabel(tr("No live session. Live > Start simulated robot, or connect one."), this);
    status_->setObjectName("teleopStatus");
    status_->setWordWrap(true);
    auto* hint = new QLabel(tr("Hold the arrow keys / WASD or a pad button to drive; "
                               "release to stop."),
                            this);
    hint->setWordWrap(true);

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(grid);
    layout->addLayout(form);
    layout->addWidget(hint);
    layout->addWidget(status_);
    layout->addStretch(1);

    renew_ = new QTimer(this);
    renew_->setInterval(kRenewMs);
    connect(renew_, &QTimer::timeout, this, [this] { emit drive(linear(), angular()); });
    deactivate();
}

TeleopPad::~TeleopPad() {
    if (active_) qApp->removeEventFilter(this);
}

QToolButton* TeleopPad::addButton(const QString& name, const QString& text, Direction d) {
    auto* b = new QToolButton(this);
    b->setObjectName(name);
    b->setText(text);
    b->setMinimumSize(44, 44);
    connect(b, &QToolButton::pressed, this, [this, d] {
        buttons_ |= d;
        update();
    });
    connect(b, &QToolButton::released, this, [this, d] {
        buttons_ &= ~static_cast<unsigned>(d);
        update();
    });
    return b;
}

void TeleopPad::activate(double max_linear, double max_angular) {
    linear_->setRange(0.0, max_linear);
    angular_->setRange(0.0, max_angular);
    if (linear_->value() <= 0.0) linear_->setValue(std::min(0.2, max_linear));
    if (angular_->value() <= 0.0) angular_->setValue(std::min(0.6, max_angular));
    for (QWidget* w : findChildren<QWidget*>()) w->setEnabled(true);
    if (!active_) qApp->installEventFilter(this);
    active_ = true;
}

void TeleopPad::deactivate() {
    if (active_) qApp->removeEventFilter(this);
    active_ = false;
    keys_ = buttons_ = 0;
    update();
    for (QToolButton* b : findChildren<QToolButton*>()) b->setEnabled(false);
}

void TeleopPad::setSpeeds(double linear, double angular) {
    linear_->setValue(linear);
    angular_->setValue(angular);
}

void TeleopPad::setStatus(const QString& text) { status_->setText(text); }
QString TeleopPad::statusText() const { return status_->text(); }

double TeleopPad::linear() const {
    const unsigned h = held();
    return linear_->value() * ((h & Forward ? 1.0 : 0.0) - (h & Back ? 1.0 : 0.0));
}

double TeleopPad::angular() const {
    const unsigned h = held();
    return angular_->value() * ((h & Left ? 1.0 : 0.0) - (h & Right ? 1.0 : 0.0));
}

void TeleopPad::update() {
    const bool held_now = held() != 0;
    if (held_now) {
        emit drive(linear(), angular());
        if (!renew_->isActive()) renew_->start();
    } else {
        renew_->stop();
        if (was_held_) emit released();
    }
    was_held_ = held_now;
}

bool TeleopPad::eventFilter(QObject* watched, QEvent* event) {
    const QEvent::Type type = event->type();
    if (type == QEvent::ApplicationDeactivate ||
        (type == QEvent::WindowDeactivate && watched == window())) {
        // Focus gone: no key release will arrive, so the dead-man lets go now.
        keys_ = 0;
        update();
        return false;
    }
    if (type != QEvent::KeyPress && type != QEvent::KeyRelease && type != QEvent::ShortcutOverride)
        return false;
    auto* key = static_cast<QKeyEvent*>(event);
    const unsigned d = directionOf(key->key());
    if (d == 0 || key->modifiers() & (Qt::ControlModifier | Qt::AltModifier)) return false;
    if (QApplication::activeWindow() != window() || typingInto(QApplication::focusWidget()))
        return false;
    if (type == QEvent::ShortcutOverride) {
        key->accept();  // the arrow keys drive now, they do not step the log
        return true;
    }
    if (!key->isAutoRepeat()) {
        if (type == QEvent::KeyPress)
            keys_ |= d;
        else
            keys_ &= ~d;
        update();
    }
    return true;  // one event per key, whichever widget has the focus
}

}  // namespace rbpf::gui
