// What a restart, a new log or a failed open leaves on screen (issue 24, bugs 3, 4, 5 and 7):
// nothing of a run that is gone (an inspected particle, a comparison), and after a failed
// open the old log whole (map, plots, scores, counters), still running.
#include "FilterPanel.h"
#include "MapView.h"
#include "PlotPanel.h"
#include "ScorePanel.h"
#include "WindowDriver.h"

#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <fstream>

using namespace rbpf::gui;

namespace {

const char* const kInspectorHint = "Click a particle in the map.";
const char* const kNoComparison = "No comparison running.";

void writeFile(const QString& path, const std::string& bytes) {
    std::ofstream out(path.toStdString(), std::ios::binary);
    out << bytes;
}

/// Opens `path`, which is not a log, and returns the error box's text (the box is closed).
QString openFailing(MainWindow& w, const QString& path) {
    w.openLog(path);
    if (!test::waitFor([&] { return test::visibleErrorBox(&w) != nullptr; }, 30000)) return {};
    QMessageBox* box = test::visibleErrorBox(&w);
    const QString text = box->text();
    box->close();
    return text;
}

}  // namespace

TEST(MainWindowStaleStateTest, InspectorForgetsItsParticleOnRestartAndNewLog) {
    auto w = test::showWindow();
    test::openAndWait(*w, test::dataset("aces.clf.gz"));
    ASSERT_EQ(w->lastFrame()->snapshot->particles.size(), 30u);
    test::stepTo(*w, 3);
    w->mapView()->selectParticle(29);
    ASSERT_TRUE(w->inspectorText().startsWith("particle 29")) << w->inspectorText().toStdString();

    // Ten particles: there is no particle 29 any more, and particle 9 is another one.
    w->filterPanel()->setParticles(10);
    w->restartSession();
    ASSERT_TRUE(test::waitFor([&] { return w->lastFrame() && w->processedSteps() == 0; }));
    test::stepTo(*w, 2);
    EXPECT_EQ(w->lastFrame()->snapshot->particles.size(), 10u);
    EXPECT_FALSE(w->mapView()->selectedParticle().has_value());
    EXPECT_EQ(w->inspectorText(), kInspectorHint);
    test::screenshot(w.get(), "inspector_after_restart");

    w->mapView()->selectParticle(9);
    ASSERT_TRUE(w->inspectorText().startsWith("particle 9")) << w->inspectorText().toStdString();
    test::openAndWait(*w, test::dataset("freiburg-101.clf.gz"));
    test::stepTo(*w, 1);
    EXPECT_FALSE(w->mapView()->selectedParticle().has_value());
    EXPECT_EQ(w->inspectorText(), kInspectorHint);
}

TEST(MainWindowStaleStateTest, CompareResultEndsWithItsLog) {
    auto w = test::showWindow();
    test::openAndWait(*w, test::dataset("aces.clf.gz"));
    test::stepTo(*w, 2);
    w->startCompare();
    ASSERT_TRUE(test::waitFor([&] { return w->compareView() && w->lastCompareFrame(); }));
    ASSERT_TRUE(test::labelText(*w, "compareLabel").startsWith("Left:"))
        << test::labelText(*w, "compareLabel").toStdString();

    test::openAndWait(*w, test::dataset("freiburg-101.clf.gz"));
    test::stepTo(*w, 3);  // frames of the old comparison still queued would show by now
    EXPECT_EQ(w->compareView(), nullptr);
    EXPECT_EQ(w->lastCompareFrame(), nullptr);
    EXPECT_EQ(test::labelText(*w, "compareLabel"), kNoComparison);
    test::screenshot(w.get(), "compare_cleared_by_new_log");

    // A comparison started on the new log runs on it, at the new log's step.
    w->startCompare();
    ASSERT_TRUE(test::waitFor(
        [&] { return w->lastCompareFrame() && w->lastCompareFrame()->processed == 3; }));
    EXPECT_TRUE(test::labelText(*w, "compareLabel").contains("at step 3"))
        << test::labelText(*w, "compareLabel").toStdString();
}

TEST(MainWindowStaleStateTest, FailedOpenKeepsTheOldLogWholeAndRunning) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString bad = dir.filePath("hostname");
    writeFile(bad, "build-host\n");
    auto w = test::showWindow();
    const QString aces = test::dataset("aces.clf.gz");
    test::openAndWait(*w, aces);
    test::stepTo(*w, 5);
    w->startCompare();
    ASSERT_TRUE(test::waitFor(
        [&] { return w->lastCompareFrame() && w->lastCompareFrame()->processed == 5; }));
    const FramePtr before = w->lastFrame();
    const QString title = w->windowTitle(), summary = w->summaryText();
    const QString step_label = test::labelText(*w, "stepLabel");
    ASSERT_TRUE(step_label.startsWith("step 5 / ")) << step_label.toStdString();

    EXPECT_FALSE(openFailing(*w, bad).isEmpty());
    // Everything still shows aces at step 5: map, plots, scores, counters, title, summary.
    EXPECT_EQ(w->currentLog(), aces);
    EXPECT_EQ(w->lastFrame(), before);
    EXPECT_EQ(w->mapView()->frame(), before);
    EXPECT_EQ(w->plotPanel()->stats().size(), 5u);
    EXPECT_TRUE(w->scorePanel()->hasReference());
    EXPECT_EQ(w->windowTitle(), title);
    EXPECT_EQ(w->summaryText(), summary);
    EXPECT_EQ(test::labelText(*w, "stepLabel"), step_label);
    EXPECT_TRUE(test::labelText(*w, "runStatus").contains("step 5"))
        << test::labelText(*w, "runStatus").toStdString();
    EXPECT_NE(w->compareView(), nullptr);
    test::screenshot(w.get(), "failed_open_keeps_old_log");

    // ... and it runs on: the next step is aces' step 6, in both runs.
    test::stepTo(*w, 6);
    EXPECT_EQ(w->plotPanel()->stats().size(), 6u);
    EXPECT_TRUE(test::labelText(*w, "stepLabel").startsWith("step 6 / "));
    EXPECT_TRUE(test::waitFor([&] { return w->lastCompareFrame()->processed == 6; }));
}

TEST(MainWindowStaleStateTest, NonLogIsNamedNeitherCarmenNorRawlog) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    auto w = test::showWindow();
    // Text (taken for CARMEN by its content) without one laser line, and binary data that is
    // no MRPT serialization: both in `rbpf info`'s words for a file of no known format.
    const QString text = dir.filePath("hostname"), binary = dir.filePath("noise.bin");
    writeFile(text, "build-host\n");
    writeFile(binary, std::string("\x01\x02\x03\xff\xfe\x00\x10 binary", 14));
    for (const QString& path : {text, binary}) {
        const QString message = openFailing(*w, path);
        EXPECT_TRUE(message.contains("neither CARMEN text nor an MRPT rawlog"))
            << message.toStdString();
        EXPECT_TRUE(message.contains(path)) << message.toStdString();
        EXPECT_FALSE(message.contains("no laser scans")) << message.toStdString();
    }
    w->openLog(text);
    ASSERT_TRUE(test::waitFor([&] { return test::visibleErrorBox(w.get()) != nullptr; }, 30000));
    test::screenshot(test::visibleErrorBox(w.get()), "not_a_log_dialog");
}
