// The window's size and its docks' text on a 1366 x 768 laptop screen (CMake runs these under
// Xvfb with that screen; issue 24, bugs 2 and 8): the window starts within the screen, a size
// saved on a larger screen is brought within it, long inspector text scrolls instead of
// growing the window, and the Scores panel shows its last line when its lines wrap.
#include "FilterPanel.h"
#include "MapView.h"
#include "ParamForm.h"
#include "ScopedSettings.h"
#include "WindowDriver.h"

#include <QComboBox>
#include <QDockWidget>
#include <QLineEdit>
#include <QScreen>
#include <QScrollArea>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace rbpf::gui;

namespace {

QRect available(const QWidget& w) { return w.screen()->availableGeometry(); }

}  // namespace

TEST(MainWindowLayoutTest, StartsWithinTheScreen) {
    auto w = test::showWindow();
    const QRect screen = available(*w);
    std::printf("available %dx%d, window %dx%d (frame %dx%d)\n", screen.width(), screen.height(),
                w->width(), w->height(), w->frameGeometry().width(), w->frameGeometry().height());
    EXPECT_LE(w->width(), screen.width() * 0.9 + 1);
    EXPECT_LE(w->height(), screen.height() * 0.9 + 1);
    EXPECT_LE(w->width(), 1280);
    EXPECT_LE(w->height(), 720);
    EXPECT_GE(w->height(), 480);  // not a toy window either
    const auto* timeline = w->findChild<QWidget*>("timeline");
    ASSERT_NE(timeline, nullptr);
    EXPECT_GE(timeline->width(), 160);  // the docks leave the timeline room to drag
    test::screenshot(w.get(), "window_start_size_laptop");
}

TEST(MainWindowLayoutTest, LongInspectorTextScrollsInsteadOfGrowingTheWindow) {
    auto w = test::showWindow();
    ASSERT_TRUE(w->registry().contains("annealed-ga")) << "the plugin is not built";
    const QSize start = w->size();
    test::openAndWait(*w, test::dataset("aces.clf.gz"));
    ASSERT_TRUE(w->filterPanel()->selectFilter("annealed-ga"));
    w->filterPanel()->setParticles(8);
    w->restartSession();
    ASSERT_TRUE(test::waitFor([&] { return w->lastFrame() && w->processedSteps() == 0; }));
    // The proposal's match and Gaussian make the inspector's text its longest (eight lines).
    const auto longText = [&] {
        const auto& snap = *w->lastFrame()->snapshot;
        const auto& q = snap.particles[snap.best_index].proposal;
        return q.has_gaussian && q.has_match;
    };
    for (std::size_t n = 1; n <= 60 && !longText(); ++n) test::stepTo(*w, n);
    ASSERT_TRUE(longText()) << "no match in 60 steps";
    w->mapView()->selectParticle(w->lastFrame()->snapshot->best_index);
    ASSERT_TRUE(w->inspectorText().contains("Gaussian mu"));
    test::settleLayout();
    EXPECT_EQ(w->size(), start);
    EXPECT_LE(w->frameGeometry().height(), available(*w).height());
    test::screenshot(w.get(), "inspector_long_text_laptop");

    // A comparison splits the map area; its wrapped text and the scores' must not grow it.
    w->startCompare();
    ASSERT_TRUE(test::waitFor([&] {
        return w->lastCompareFrame() && w->lastCompareFrame()->processed == w->processedSteps();
    }));
    test::settleLayout();
    EXPECT_EQ(w->size(), start);
    test::screenshot(w.get(), "compare_laptop");
}

TEST(MainWindowLayoutTest, SizeSavedOnALargerScreenIsBroughtWithinThisOne) {
    QTemporaryDir settings_dir;
    ASSERT_TRUE(settings_dir.isValid());
    test::ScopedSettings scoped(settings_dir.path());
    {
        MainWindowOptions o = test::windowOptions();
        o.use_settings = true;
        auto w = test::showWindow(o);
        w->resize(1900, 1150);  // as a 1920 x 1200 screen would let it be
        test::settleLayout();
        ASSERT_EQ(w->size(), QSize(1900, 1150));
        w->close();
    }
    MainWindowOptions o = test::windowOptions();
    o.use_settings = true;
    auto w = test::showWindow(o);
    EXPECT_LE(w->width(), available(*w).width());
    EXPECT_LE(w->height(), available(*w).height());
}

TEST(MainWindowLayoutTest, ScoresShowTheirLastLineWhenTheAteLineWraps) {
    auto w = test::showWindow();
    test::openAndWait(*w, test::dataset("aces.clf.gz"));  // with aces.ref.txt and .relations
    test::stepTo(*w, 10);
    auto* text = w->findChild<QLabel*>("scoreText");
    ASSERT_NE(text, nullptr);
    ASSERT_TRUE(text->text().contains("ATE RMSE")) << text->text().toStdString();
    ASSERT_TRUE(text->text().contains("Relative error")) << text->text().toStdString();
    // A narrow right column: the ATE line wraps.
    w->resizeDocks({w->findChild<QDockWidget*>("scoreDock")}, {240}, Qt::Horizontal);
    test::settleLayout();
    const int lines = text->text().count('\n') + 1;
    const int needed = text->heightForWidth(text->width());
    ASSERT_GT(needed, lines * text->fontMetrics().lineSpacing()) << "no line wraps";
    // Every line, the relative error last, is on screen: not cut off by the dock.
    EXPECT_GE(text->visibleRegion().boundingRect().height(), needed)
        << "label " << text->width() << "x" << text->height() << ", text needs " << needed;
    test::screenshot(w->findChild<QDockWidget*>("scoreDock"), "scores_wrapped_laptop");
}

TEST(MainWindowLayoutTest, ComparisonAndWrappedScoresDoNotGrowANarrowWindow) {
    auto w = test::showWindow();
    w->resize(1152, 720);  // where a 1280 x 1024 screen starts it
    test::settleLayout();
    const QSize start = w->size();
    ASSERT_EQ(start, QSize(1152, 720));
    test::openAndWait(*w, test::dataset("aces.clf.gz"));
    test::stepTo(*w, 10);
    w->startCompare();
    ASSERT_TRUE(test::waitFor(
        [&] { return w->lastCompareFrame() && w->lastCompareFrame()->processed == 10; }));
    test::settleLayout();
    EXPECT_EQ(w->size(), start);
    test::screenshot(w.get(), "compare_narrow_window");
}

// Every parameter's value is shown whole in the Filter panel at the window's start size: a name
// and a value that do not both fit put the value under the name (mrpt-rbpf's "MappingApplication"
// and "pfOptimalProposal" were cut to "MappingApplic...").
TEST(MainWindowLayoutTest, ParameterValuesAreShownWhole) {
    auto w = test::showWindow();
    FilterPanel* panel = w->filterPanel();
    auto* scroll = panel->findChild<QScrollArea*>();
    ASSERT_NE(scroll, nullptr);
    for (const char* filter : {"mrpt-rbpf", "annealed-ga"}) {
        if (!panel->selectFilter(filter)) continue;
        test::settleLayout();
        int checked = 0;
        for (auto* e : panel->form()->findChildren<QWidget*>()) {
            QString text;
            if (auto* line = qobject_cast<QLineEdit*>(e))
                text = line->text();
            else if (auto* combo = qobject_cast<QComboBox*>(e))
                text = combo->currentText();
            else
                continue;
            if (text.isEmpty()) continue;
            ++checked;
            const int needed = e->fontMetrics().horizontalAdvance(text);
            EXPECT_GE(e->width(), needed + 8) << filter << "." << e->objectName().toStdString()
                                              << ": '" << text.toStdString() << "'";
            const int right = e->mapTo(scroll->viewport(), QPoint(e->width(), 0)).x();
            EXPECT_LE(right, scroll->viewport()->width())
                << filter << "." << e->objectName().toStdString() << " runs out of the panel";
        }
        EXPECT_GT(checked, 2) << filter;
        test::screenshot(w.get(), QString("filter_panel_values_whole_%1").arg(filter));
    }
}
