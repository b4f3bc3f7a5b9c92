// The Live menu of the real main window against the simulated robot (a pty Kobuki and a
// loopback SCIP lidar, the hardware code path): teleoperation by keys and pad with the
// dead-man release, a wall that stops the robot, the scripted tour, the saved session folder,
// and devices that do not answer.
#include "FilterPanel.h"
#include "GuiTestSupport.h"
#include "MainWindow.h"
#include "PlotPanel.h"
#include "ScorePanel.h"
#include "TeleopPad.h"
#include "WindowDriver.h"

#include <rbpf/live/LiveSession.h>
#include <rbpf/live/SimulatedRobot.h>
#include <rbpf/sim/Lidar.h>
#include <rbpf/sim/World.h>

#include <QAction>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QLabel>
#include <QMessageBox>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QToolButton>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

using namespace rbpf;
using namespace rbpf::gui;

namespace {

class LiveWindowTest : public ::testing::Test {
   protected:
    void SetUp() override {
        test::app();
        ASSERT_TRUE(root_.isValid());
        MainWindowOptions o;
        o.plugin_paths = {RBPF_PLUGIN_DIR};
        o.use_settings = false;
        o.live_output_root = root_.path();
        window_ = std::make_unique<MainWindow>(o);
        window_->resize(1500, 950);
        window_->show();
        window_->activateWindow();
        ASSERT_TRUE(QTest::qWaitForWindowActive(window_.get()));
    }
    void TearDown() override {
        for (QMessageBox* box : window_->findChildren<QMessageBox*>()) box->close();
        window_.reset();
    }
    QAction* action(const char* name) { return window_->findChild<QAction*>(name); }
    /// Starts the simulated robot from the menu and waits for `steps` mapped Steps.
    void startSimulated(std::size_t steps) {
        ASSERT_NE(action("startSimulatedRobot"), nullptr);
        action("startSimulatedRobot")->trigger();
        ASSERT_TRUE(test::waitFor([&] { return window_->liveSession() != nullptr; }, 20000));
        ASSERT_TRUE(test::waitFor([&] { return window_->processedSteps() >= steps; }, 20000));
    }
    live::SimulatedKobuki& kobuki() { return window_->liveSession()->simulator()->kobuki(); }
    /// Stops the session from the menu and returns the folder it was saved in.
    QString stopAndWaitForFolder() {
        action("stopLive")->trigger();
        if (!test::waitFor([&] { return !window_->lastLiveFolder().isEmpty(); }, 30000)) return {};
        return window_->lastLiveFolder();
    }
    QTemporaryDir root_;
    std::unique_ptr<MainWindow> window_;
};

QMessageBox* visibleErrorBox(QWidget* w) {
    for (QMessageBox* box : w->findChildren<QMessageBox*>())
        if (box->isVisible()) return box;
    return nullptr;
}

// A hardware config whose devices are not there (the connection times out after 0.5 s).
QString writeUnreachableRobot(const QTemporaryDir& dir) {
    const QString config = dir.filePath("hw.yaml");
    std::ofstream out(config.toStdString());
    out << "connect_timeout_s: 0.5\nkobuki: {port: /nonexistent/kobuki}\n"
           "lidar: {driver: hokuyo, port: /nonexistent/ttyACM0}\n";
    return config;
}

double distance(const Pose2& a, const Pose2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

}  // namespace

TEST_F(LiveWindowTest, SimulatedRobotDrivenByKeysAndPadStopsOnRelease) {
    startSimulated(3);
    TeleopPad* pad = window_->teleopPad();
    ASSERT_TRUE(pad->active());
    pad->setSpeeds(0.2, 0.6);
    EXPECT_FALSE(action("startSimulatedRobot")->isEnabled());  // one session at a time

    // Up held for 0.8 s: forward at the pad's 0.2 m/s, renewed past the 0.5 s dead-man.
    const Pose2 start = kobuki().truePose();
    QTest::keyPress(window_.get(), Qt::Key_Up);
    ASSERT_TRUE(test::waitFor([&] { return kobuki().lastCommand().speed_mm_s == 200; }, 2000));
    QTest::qWait(800);
    EXPECT_EQ(kobuki().lastCommand().speed_mm_s, 200);
    EXPECT_EQ(kobuki().lastCommand().radius_mm, 0);
    EXPECT_GT(distance(kobuki().truePose(), start), 0.12);
    test::screenshot(window_.get(), "live_teleop_window");
    QTest::keyRelease(window_.get(), Qt::Key_Up);
    // Released: stopped at once (not after the dead-man timeout).
    ASSERT_TRUE(
        test::waitFor([&] { return kobuki().lastCommand() == live::kobuki::BaseControl{}; }, 150));

    // The Right arrow turns the robot; it does not step the log.
    QTest::keyPress(window_.get(), Qt::Key_D);
    ASSERT_TRUE(test::waitFor([&] { return kobuki().lastCommand().radius_mm == 1; }, 2000));
    EXPECT_LT(kobuki().lastCommand().speed_mm_s, 0);  // clockwise: right wheel backwards
    QTest::keyRelease(window_.get(), Qt::Key_D);
    ASSERT_TRUE(
        test::waitFor([&] { return kobuki().lastCommand() == live::kobuki::BaseControl{}; }, 150));

    // The on-screen pad: press and hold "left", release.
    auto* left = pad->findChild<QToolButton*>("teleopLeft");
    ASSERT_NE(left, nullptr);
    QTest::mousePress(left, Qt::LeftButton);
    ASSERT_TRUE(test::waitFor([&] { return kobuki().lastCommand().radius_mm == 1; }, 2000));
    EXPECT_GT(kobuki().lastCommand().speed_mm_s, 0);  // anticlockwise
    QTest::qWait(700);
    EXPECT_EQ(kobuki().lastCommand().radius_mm, 1);  // still held: still renewed
    QTest::mouseRelease(left, Qt::LeftButton);
    ASSERT_TRUE(
        test::waitFor([&] { return kobuki().lastCommand() == live::kobuki::BaseControl{}; }, 150));
    EXPECT_TRUE(pad->statusText().contains("kobuki connected")) << pad->statusText().toStdString();
    test::screenshot(pad, "live_teleop_pad");

    // Paused, the recording goes on; stopping maps what was received and saves the folder.
    window_->pause();
    ASSERT_TRUE(test::waitFor([&] { return !window_->isPlaying(); }, 5000));
    QTest::qWait(500);
    const QString folder = stopAndWaitForFolder();
    ASSERT_FALSE(folder.isEmpty());
    EXPECT_FALSE(pad->active());
    for (const char* f : {"live.rawlog", "map.png", "map.pgm", "map.yaml", "report.json",
                          "live.json", "trajectory.txt", "ground-truth.txt"})
        EXPECT_TRUE(QFile::exists(QDir(folder).filePath(f))) << f;
    QImage map(QDir(folder).filePath("map.png"));
    EXPECT_FALSE(map.isNull());
    QFile json(QDir(folder).filePath("live.json"));
    ASSERT_TRUE(json.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(json.readAll());
    // Every Step recorded was mapped.
    const auto field = [&](const QString& key) {
        const int at = text.indexOf("\"" + key + "\": ");
        return at < 0 ? -1 : text.mid(at + key.size() + 4).section(',', 0, 0).toInt();
    };
    EXPECT_TRUE(text.contains("\"stop_reason\": \"stopped by the user\"")) << text.toStdString();
    EXPECT_GT(field("steps_recorded"), 3);
    EXPECT_EQ(field("steps_recorded"), field("steps_processed"));
    EXPECT_TRUE(action("startSimulatedRobot")->isEnabled());
}

// Driven by the Up key until it meets a wall, the simulated robot stops against it: the
// status says the bumper refuses forward motion, and the base touches the wall without entering
// it. Backing away (Down) clears the bumper.
TEST_F(LiveWindowTest, TeleopIntoAWallStopsAtItWithTheBumperShown) {
    startSimulated(2);
    live::SimulatedRobot& robot = *window_->liveSession()->simulator();
    const Pose2 start = robot.truePose();
    const double ahead = sim::castRay(robot.world(), start.x, start.y, start.theta, 10.0);
    ASSERT_LT(ahead, 6.0) << "a wall within 20 s at the default 0.3 m/s teleop limit";
    window_->teleopPad()->setSpeeds(0.3, 0.6);
    QTest::keyPress(window_.get(), Qt::Key_Up);
    ASSERT_TRUE(test::waitFor([&] { return kobuki().lastCommand().speed_mm_s == 300; }, 2000));
    const auto status = [&] { return window_->teleopPad()->statusText(); };
    ASSERT_TRUE(test::waitFor([&] { return status().contains("BUMPER/CLIFF: forward refused"); },
                              1000.0 * (ahead / 0.3 + 5.0)))
        << status().toStdString();
    const Pose2 stopped = robot.truePose();
    std::printf("teleop: wall %.3f m ahead, stopped after %.3f m\n", ahead,
                distance(stopped, start));
    EXPECT_FALSE(sim::discHitsWall(robot.world(), stopped.x, stopped.y, live::kobuki::kBaseRadius));
    EXPECT_TRUE(
        sim::discHitsWall(robot.world(), stopped.x, stopped.y, live::kobuki::kBaseRadius + 0.002));
    QTest::qWait(500);  // the key still held: the driver keeps refusing, the base stays put
    EXPECT_LT(distance(robot.truePose(), stopped), 1e-6);
    test::screenshot(window_.get(), "live_teleop_bumper");
    QTest::keyRelease(window_.get(), Qt::Key_Up);
    QTest::keyPress(window_.get(), Qt::Key_Down);
    EXPECT_TRUE(test::waitFor([&] { return !status().contains("BUMPER"); }, 3000))
        << status().toStdString();
    QTest::keyRelease(window_.get(), Qt::Key_Down);
}

TEST_F(LiveWindowTest, TourFromTheMenuEndsTheSessionAndSavesTheMap) {
    startSimulated(2);
    action("driveTour")->trigger();
    // While it drives, the run is scored against the simulator's ground truth (50 poses in).
    ASSERT_TRUE(test::waitFor(
        [&] {
            const QString t = window_->scorePanel()->text();
            const auto n = QRegularExpression("\\((\\d+) matched").match(t);
            return t.contains("the simulator's ground truth") && n.hasMatch() &&
                   n.captured(1).toInt() >= 50;
        },
        30000))
        << window_->scorePanel()->text().toStdString();
    {
        const QString t = window_->scorePanel()->text();
        const QRegularExpression rmse("ATE RMSE ([0-9.]+) m");
        const auto m = rmse.match(t);
        ASSERT_TRUE(m.hasMatch()) << t.toStdString();
        EXPECT_LT(m.captured(1).toDouble(), 0.3) << t.toStdString();
        EXPECT_TRUE(t.contains(" 0 unmatched")) << t.toStdString();
        EXPECT_FALSE(window_->plotPanel()->positionErrorPoints().isEmpty());
    }
    test::screenshot(window_.get(), "live_scored_against_ground_truth");
    // The lab tour takes ~30 s; the session ends by itself when it is done.
    ASSERT_TRUE(test::waitFor([&] { return !window_->lastLiveFolder().isEmpty(); }, 90000));
    const QString folder = window_->lastLiveFolder();
    QFile json(QDir(folder).filePath("live.json"));
    ASSERT_TRUE(json.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(json.readAll());
    EXPECT_TRUE(text.contains("\"stop_reason\": \"tour complete\"")) << text.toStdString();
    EXPECT_TRUE(text.contains("\"tour_complete\": true"));
    QImage map(QDir(folder).filePath("map.png"));
    ASSERT_FALSE(map.isNull());
    test::screenshot(window_.get(), "live_tour_done");
    // The recording is a log like any other: it opens and steps.
    window_->openLog(QDir(folder).filePath("live.rawlog"));
    ASSERT_TRUE(test::waitFor([&] { return window_->lastFrame() != nullptr; }, 20000));
    window_->stepOnce();
    ASSERT_TRUE(test::waitFor([&] { return window_->processedSteps() == 1; }, 20000));
}

TEST_F(LiveWindowTest, ClosingTheWindowMidSessionSavesEverything) {
    startSimulated(5);
    window_.reset();  // mid-session: the worker maps what was queued and writes the folder
    const QStringList sessions = QDir(root_.path()).entryList(QDir::Dirs | QDir::NoDotAndDotDot);
    ASSERT_EQ(sessions.size(), 1);
    const QDir folder(QDir(root_.path()).filePath(sessions.front()));
    EXPECT_TRUE(folder.exists("live.rawlog"));
    EXPECT_TRUE(folder.exists("map.png"));
    QFile json(folder.filePath("live.json"));
    ASSERT_TRUE(json.open(QIODevice::ReadOnly));
    EXPECT_TRUE(QString::fromUtf8(json.readAll()).contains("window closed"));
    window_ = std::make_unique<MainWindow>();  // for TearDown
}

// Closed while a key drives the robot: the window used to crash in QWidget's destructor, when
// hiding it let the key go and the pad called into the session already destroyed.
TEST_F(LiveWindowTest, ClosingTheWindowWhileDrivingSavesEverything) {
    startSimulated(2);
    QTest::keyPress(window_.get(), Qt::Key_Up);
    ASSERT_TRUE(test::waitFor([&] { return kobuki().lastCommand().speed_mm_s > 0; }, 2000));
    window_.reset();
    const QStringList sessions = QDir(root_.path()).entryList(QDir::Dirs | QDir::NoDotAndDotDot);
    ASSERT_EQ(sessions.size(), 1);
    const QDir folder(QDir(root_.path()).filePath(sessions.front()));
    EXPECT_TRUE(folder.exists("live.rawlog"));
    EXPECT_TRUE(folder.exists("map.png"));
    window_ = std::make_unique<MainWindow>();  // for TearDown
}

TEST_F(LiveWindowTest, DevicesThatDoNotAnswerGiveADialog) {
    QTemporaryDir dir;
    const QString config = writeUnreachableRobot(dir);
    window_->connectRobot(config);
    ASSERT_TRUE(test::waitFor([&] { return visibleErrorBox(window_.get()) != nullptr; }, 20000));
    EXPECT_TRUE(
        visibleErrorBox(window_.get())->text().contains("kobuki: cannot open /nonexistent/kobuki"))
        << visibleErrorBox(window_.get())->text().toStdString();
    test::screenshot(window_.get(), "live_device_error");
    visibleErrorBox(window_.get())->close();
    ASSERT_TRUE(test::waitFor([&] { return action("startSimulatedRobot")->isEnabled(); }, 5000));
    EXPECT_EQ(window_->liveSession(), nullptr);

    const QString bad = dir.filePath("bad.yaml");
    {
        std::ofstream out(bad.toStdString());
        out << "teleop: {max_linear: fast}\n";
    }
    window_->connectRobot(bad);
    ASSERT_TRUE(test::waitFor([&] { return visibleErrorBox(window_.get()) != nullptr; }, 5000));
    EXPECT_TRUE(visibleErrorBox(window_.get())->text().contains("teleop.max_linear"));
    visibleErrorBox(window_.get())->close();
    // Still alive: the simulated robot starts.
    startSimulated(2);
}

// A live start whose devices do not answer leaves the log shown as it was: its map, its summary,
// its step, and it steps on (the views were cleared before the devices were asked).
TEST_F(LiveWindowTest, AFailedLiveStartKeepsTheLogShown) {
    window_->openLog(test::dataset("aces.clf.gz"));
    ASSERT_TRUE(test::waitFor([&] { return window_->lastFrame() != nullptr; }, 30000));
    for (std::size_t n = 1; n <= 5; ++n) {
        window_->stepOnce();
        ASSERT_TRUE(test::waitFor([&] { return window_->processedSteps() == n; }));
    }
    const QString summary = window_->summaryText();
    const QImage map_before = window_->lastFrame()->map_image;
    QTemporaryDir dir;
    const QString config = writeUnreachableRobot(dir);
    window_->connectRobot(config);
    ASSERT_TRUE(test::waitFor([&] { return visibleErrorBox(window_.get()) != nullptr; }, 20000));
    visibleErrorBox(window_.get())->close();
    ASSERT_TRUE(test::waitFor([&] { return action("startSimulatedRobot")->isEnabled(); }, 5000));
    EXPECT_EQ(window_->summaryText(), summary);
    EXPECT_TRUE(window_->currentLog().endsWith("aces.clf.gz"));
    ASSERT_TRUE(window_->lastFrame());
    EXPECT_EQ(window_->processedSteps(), 5u);
    EXPECT_EQ(window_->lastFrame()->map_image, map_before);
    auto* step = window_->findChild<QLabel*>("stepLabel");
    ASSERT_NE(step, nullptr);
    EXPECT_TRUE(step->text().startsWith("step 5 / ")) << step->text().toStdString();
    window_->stepOnce();
    EXPECT_TRUE(test::waitFor([&] { return window_->processedSteps() == 6; }));
    test::screenshot(window_.get(), "live_failed_start_keeps_the_log");
}

// A live config is run as `rbpf live CONFIG` runs it: its filter settings are shown in the
// Filter panel and mapped with, and its duration ends the session.
TEST_F(LiveWindowTest, ALiveConfigsFilterAndDurationAreThoseRun) {
    QTemporaryDir dir;
    const QString config = dir.filePath("sim.yaml");
    {
        std::ofstream out(config.toStdString());
        out << "simulated: true\nduration_s: 3\n"
               "filter: {name: basic, particles: 7, seed: 11, params: {srr: 0.15}}\n";
    }
    window_->connectRobot(config);
    EXPECT_EQ(window_->filterPanel()->filterName(), "basic");
    EXPECT_EQ(window_->filterPanel()->config().particles, 7u);
    EXPECT_EQ(window_->filterPanel()->config().seed, 11u);
    EXPECT_DOUBLE_EQ(window_->filterPanel()->params().getDouble("srr"), 0.15);
    ASSERT_TRUE(test::waitFor([&] { return !window_->lastLiveFolder().isEmpty(); }, 30000));
    QFile json(QDir(window_->lastLiveFolder()).filePath("live.json"));
    ASSERT_TRUE(json.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(json.readAll());
    EXPECT_TRUE(text.contains("\"stop_reason\": \"duration\"")) << text.toStdString();
    EXPECT_TRUE(text.contains("\"filter\": \"basic\"")) << text.toStdString();
    EXPECT_TRUE(text.contains("\"particles\": 7")) << text.toStdString();
    // The summary's real-time factor says what it measures.
    EXPECT_TRUE(window_->summaryText().contains("seconds of data mapped per second of filter time"))
        << window_->summaryText().toStdString();
    QFile report(QDir(window_->lastLiveFolder()).filePath("report.json"));
    ASSERT_TRUE(report.open(QIODevice::ReadOnly));
    EXPECT_TRUE(QString::fromUtf8(report.readAll()).contains("\"srr\": 0.15"));
}

// Issue 24, bug 6: once stopped, the session is a log of the Steps it recorded: the counter
// read "step 902 / 0".
TEST_F(LiveWindowTest, StoppedSessionCountsTheStepsItRecorded) {
    startSimulated(5);
    const QString folder = stopAndWaitForFolder();
    ASSERT_FALSE(folder.isEmpty());
    // The last frame comes after the folder is written, with every recorded Step mapped.
    ASSERT_TRUE(test::waitFor([&] { return window_->lastFrame()->at_end; }, 20000));
    const std::size_t n = window_->processedSteps();
    EXPECT_GE(n, 5u);
    const QString label = test::labelText(*window_, "stepLabel");
    EXPECT_TRUE(label.startsWith(QString("step %1 / %1 ").arg(n))) << label.toStdString();
    test::screenshot(window_.get(), "live_stopped_step_counter");
    // A step back and forth again stays within the recording.
    window_->seekTo(n - 1);
    ASSERT_TRUE(test::waitFor([&] { return window_->processedSteps() == n - 1; }));
    EXPECT_TRUE(test::labelText(*window_, "stepLabel")
                    .startsWith(QString("step %1 / %2 ").arg(n - 1).arg(n)));
}

// Issue 24, bug 4: a comparison on a log does not survive into a live session.
TEST_F(LiveWindowTest, ALiveSessionEndsTheComparisonOfTheLogBefore) {
    test::openAndWait(*window_, test::dataset("aces.clf.gz"));
    test::stepTo(*window_, 2);
    window_->startCompare();
    ASSERT_TRUE(test::waitFor([&] { return window_->lastCompareFrame() != nullptr; }));
    ASSERT_TRUE(test::labelText(*window_, "compareLabel").startsWith("Left:"));
    startSimulated(3);
    EXPECT_EQ(window_->compareView(), nullptr);
    EXPECT_EQ(window_->lastCompareFrame(), nullptr);
    EXPECT_EQ(test::labelText(*window_, "compareLabel"), "No comparison running.");
    test::screenshot(window_.get(), "live_after_compare");
    ASSERT_FALSE(stopAndWaitForFolder().isEmpty());
}
