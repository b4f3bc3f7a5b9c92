#pragma once

// Teleoperation of a live robot: an on-screen pad (hold a button to drive, release to stop),
// the keyboard (arrow keys and WASD, held; autorepeat ignored) and two speed limits. While
// any direction is held it emits drive() at once and every 100 ms (the renewal the driver's
// dead-man needs); when the last one is released, the window loses focus or the pad is
// disabled it emits released() once. It sends nothing itself: MainWindow connects it to the
// LiveSession.

#include <QWidget>

class QDoubleSpinBox;
class QLabel;
class QTimer;
class QToolButton;

namespace rbpf::gui {

class TeleopPad : public QWidget {
    Q_OBJECT
   public:
    enum Direction : unsigned { Forward = 1, Back = 2, Left = 4, Right = 8 };

    explicit TeleopPad(QWidget* parent = nullptr);
    ~TeleopPad() override;

    /// Enables the pad and the keys (for a live session) and sets the spin boxes' ranges to
    /// the session's limits (m/s, rad/s); the current values are clamped to them.
    void activate(double max_linear, double max_angular);
    /// Disables pad and keys; a held direction is released.
    void deactivate();
    bool active() const { return active_; }

    /// The command the held directions make now (m/s, rad/s).
    double linear() const;
    double angular() const;
    unsigned held() const { return keys_ | buttons_; }
    void setSpeeds(double linear, double angular);
    void setStatus(const QString& text);
    QString statusText() const;

   signals:
    void drive(double v, double w);
    void released();

   protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

   private:
    void update();
    QToolButton* addButton(const QString& name, const QString& text, Direction d);

    bool active_ = false;
    unsigned keys_ = 0, buttons_ = 0;
    bool was_held_ = false;
    QTimer* renew_ = nullptr;
    QDoubleSpinBox* linear_ = nullptr;
    QDoubleSpinBox* angular_ = nullptr;
    QLabel* status_ = nullptr;
};

}  // namespace rbpf::gui
