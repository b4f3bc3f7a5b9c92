// The parameter form built from a filter's ParamSpecs.
#include "ParamForm.h"
#include "FilterPanel.h"
#include "GuiTestSupport.h"

#include <rbpf/core/Errors.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QSpinBox>

#include <gtest/gtest.h>

using namespace rbpf;
using namespace rbpf::gui;

namespace {
std::vector<ParamSpec> sampleSpecs() {
    ParamSpec a;
    a.name = "alpha";
    a.type = ParamSpec::Type::Double;
    a.default_value = 0.25;
    a.min = 0.0;
    a.max = 1.0;
    a.description = "motion share";
    ParamSpec n;
    n.name = "iterations";
    n.type = ParamSpec::Type::Int;
    n.default_value = std::int64_t{7};
    n.min = 1;
    n.max = 20;
    ParamSpec b;
    b.name = "elitism";
    b.type = ParamSpec::Type::Bool;
    b.default_value = true;
    ParamSpec e;
    e.name = "mode";
    e.type = ParamSpec::Type::Enum;
    e.default_value = std::string("mode_s");
    e.choices = {"mode_p", "mode_s"};
    return {a, n, b, e};
}
}  // namespace

TEST(ParamFormTest, EditorsFollowSpecs) {
    test::app();
    ParamForm form;
    form.setSpecs(sampleSpecs());
    auto* alpha = qobject_cast<QDoubleSpinBox*>(form.editor("alpha"));
    auto* iterations = qobject_cast<QSpinBox*>(form.editor("iterations"));
    auto* elitism = qobject_cast<QCheckBox*>(form.editor("elitism"));
    auto* mode = qobject_cast<QComboBox*>(form.editor("mode"));
    ASSERT_NE(alpha, nullptr);
    ASSERT_NE(iterations, nullptr);
    ASSERT_NE(elitism, nullptr);
    ASSERT_NE(mode, nullptr);
    EXPECT_DOUBLE_EQ(alpha->value(), 0.25);
    EXPECT_DOUBLE_EQ(alpha->minimum(), 0.0);
    EXPECT_DOUBLE_EQ(alpha->maximum(), 1.0);
    EXPECT_TRUE(alpha->toolTip().contains("motion share"));
    EXPECT_EQ(iterations->value(), 7);
    EXPECT_EQ(iterations->maximum(), 20);
    EXPECT_TRUE(elitism->isChecked());
    EXPECT_EQ(mode->count(), 2);
    EXPECT_EQ(mode->currentText(), "mode_s");

    alpha->setValue(0.75);
    iterations->setValue(3);
    elitism->setChecked(false);
    mode->setCurrentText("mode_p");
    const ParamSet v = form.values();
    EXPECT_DOUBLE_EQ(v.getDouble("alpha"), 0.75);
    EXPECT_EQ(v.getInt("iterations"), 3);
    EXPECT_FALSE(v.getBool("elitism"));
    EXPECT_EQ(v.getString("mode"), "mode_p");

    form.setValues(ParamSet(sampleSpecs()));
    EXPECT_DOUBLE_EQ(alpha->value(), 0.25);
    EXPECT_TRUE(elitism->isChecked());
}

TEST(ParamFormTest, FilterPanelBuildsFormsForEveryRegisteredFilter) {
    test::app();
    auto registry = std::make_shared<plugin::FilterRegistry>(
        plugin::FilterRegistry::discover(std::vector<std::string>{RBPF_PLUGIN_DIR}));
    FilterPanel panel(registry);
    panel.resize(380, 700);
    for (const auto& info : registry->list()) {
        ASSERT_TRUE(panel.selectFilter(QString::fromStdString(info.name)));
        for (const auto& spec : info.params) {
            EXPECT_NE(panel.form()->editor(QString::fromStdString(spec.name)), nullptr)
                << info.name << "." << spec.name;
        }
        // Defaults straight from the form validate against the filter's own specs.
        const run::MapConfig c = panel.config();
        EXPECT_EQ(c.filter, info.name);
        EXPECT_EQ(c.params.size(), info.params.size());
        // ... and are the filter's defaults exactly: what the panel runs is what `rbpf map` runs.
        const ParamSet shown = c.resolveParams(info.params);
        const ParamSet defaults = registry->defaultParams(info.name);
        for (const auto& [name, value] : defaults.values())
            EXPECT_EQ(shown.values().at(name), value) << info.name << "." << name;
    }
    ASSERT_TRUE(panel.selectFilter("basic"));
    panel.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&panel));
    QTest::qWait(100);
    EXPECT_FALSE(test::screenshot(&panel, "filter_panel_basic").isEmpty());
    if (panel.selectFilter("annealed-ga")) {
        QTest::qWait(100);
        EXPECT_FALSE(test::screenshot(&panel, "filter_panel_annealed_ga").isEmpty());
    }
}
