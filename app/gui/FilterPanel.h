#pragma once

// Picks a filter from the registry and edits its configuration: a parameter form generated
// from its ParamSpecs, the seed, the particle count. "Restart" asks for a new run with them;
// "Compare" asks for a second session running another filter on the same log.

#include <rbpf/run/MapConfig.h>
#include "ParamForm.h"

#include <rbpf/plugin/FilterRegistry.h>

#include <QWidget>

#include <memory>

class QComboBox;
class QLabel;
class QPushButton;
class QScrollArea;
class QSpinBox;

namespace rbpf::gui {

class FilterPanel : public QWidget {
    Q_OBJECT
   public:
    FilterPanel(std::shared_ptr<const plugin::FilterRegistry> registry, QWidget* parent = nullptr);

    /// `base` with the filter, particles, seed and parameters shown. Throws ConfigError
    /// naming the key of a bad value.
    run::MapConfig config(run::MapConfig base = {}) const;
    /// `base` for the compare session: the compare filter at its defaults, same seed and
    /// particle count.
    run::MapConfig compareConfig(run::MapConfig base = {}) const;
    /// Shows the filter, particles, seed and parameters of `config` (a config file's). Throws
    /// ConfigError as MapConfig::resolveParams does, changing nothing.
    void showConfig(const run::MapConfig& config);
    /// The parameters shown, resolved (throws as config()).
    ParamSet params() const;
    /// Selects `name` (false when the registry has no such filter).
    bool selectFilter(const QString& name);
    /// Selects the filter the compare session runs (false when unknown).
    bool selectCompareFilter(const QString& name);
    void setParticles(int n);
    void setSeed(int seed);
    QString filterName() const;
    ParamForm* form() const { return form_; }
    /// The settings shown are the ones the running session uses (called when one starts).
    void markApplied();
    /// Whether the settings shown differ from those of the running session; a note says so.
    bool pending() const;

   signals:
    void restartRequested();
    void compareRequested();

   private:
    void onFilterChanged();
    /// Filter, particles, seed and every field as shown.
    QString shownState() const;
    void updatePending();

    std::shared_ptr<const plugin::FilterRegistry> registry_;
    QComboBox* filter_ = nullptr;
    QLabel* description_ = nullptr;
    ParamForm* form_ = nullptr;
    QScrollArea* scroll_ = nullptr;
    QSpinBox* seed_ = nullptr;
    QSpinBox* particles_ = nullptr;
    QComboBox* compare_filter_ = nullptr;
    QLabel* pending_ = nullptr;
    QString applied_;
};

}  // namespace rbpf::gui
