#include "FilterPanel.h"

#include <QComboBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSpinBox>
#include <QVBoxLayout>

namespace rbpf::gui {

FilterPanel::FilterPanel(std::shared_ptr<const plugin::FilterRegistry> registry, QWidget* parent)
    : QWidget(parent), registry_(std::move(registry)) {
    auto* top = new QVBoxLayout(this);
    auto* head = new QFormLayout();
    filter_ = new QComboBox(this);
    filter_->setObjectName("filterCombo");
    compare_filter_ = new QComboBox(this);
    for (const auto& info : registry_->list()) {
        filter_->addItem(QString::fromStdString(info.name));
        compare_filter_->addItem(QString::fromStdString(info.name));
        filter_->setItemData(filter_->count() - 1, QString::fromStdString(info.description),
                             Qt::ToolTipRole);
    }
    seed_ = new QSpinBox(this);
    seed_->setRange(0, 1000000000);
    seed_->setValue(1);
    particles_ = new QSpinBox(this);
    particles_->setRange(1, 5000);
    particles_->setValue(30);
    head->addRow(tr("Filter"), filter_);
    head->addRow(tr("Particles"), particles_);
    head->addRow(tr("Seed"), seed_);
    top->addLayout(head);
    description_ = new QLabel(this);
    description_->setWordWrap(true);
    top->addWidget(description_);
    form_ = new ParamForm();
    scroll_ = new QScrollArea(this);
    scroll_->setWidget(form_);
    scroll_->setWidgetResizable(true);
    top->addWidget(scroll_, 1);
    pending_ = new QLabel(tr("Changed: press Restart with these settings to apply."), this);
    pending_->setObjectName("pendingLabel");
    pending_->setWordWrap(true);
    pending_->setStyleSheet("color: #b35c00; font-weight: bold");
    pending_->hide();
    top->addWidget(pending_);
    auto* restart = new QPushButton(tr("Restart with these settings"), this);
    restart->setObjectName("restartButton");
    top->addWidget(restart);
    auto* cmp = new QHBoxLayout();
    cmp->addWidget(new QLabel(tr("Compare with"), this));
    cmp->addWidget(compare_filter_, 1);
    auto* compare = new QPushButton(tr("Compare"), this);
    cmp->addWidget(compare);
    top->addLayout(cmp);

    connect(filter_, qOverload<int>(&QComboBox::currentIndexChanged), this,
            [this](int) { onFilterChanged(); });
    connect(restart, &QPushButton::clicked, this, &FilterPanel::restartRequested);
    connect(compare, &QPushButton::clicked, this, &FilterPanel::compareRequested);
    connect(form_, &ParamForm::edited, this, &FilterPanel::updatePending);
    for (QSpinBox* box : {seed_, particles_})
        connect(box, qOverload<int>(&QSpinBox::valueChanged), this, &FilterPanel::updatePending);
    selectFilter(run::kDefaultFilter);  // when its plugin was found; else the first filter
    onFilterChanged();
    markApplied();
}

QString FilterPanel::shownState() const {
    return filter_->currentText() + "\n" + QString::number(particles_->value()) + "\n" +
           QString::number(seed_->value()) + "\n" + form_->shownText();
}

void FilterPanel::markApplied() {
    applied_ = shownState();
    updatePending();
}

bool FilterPanel::pending() const { return shownState() != applied_; }

void FilterPanel::updatePending() { pending_->setVisible(pending()); }

void FilterPanel::onFilterChanged() {
    const std::string name = filter_->currentText().toStdString();
    if (name.empty() || !registry_->contains(name)) {
        form_->setSpecs({});
        description_->clear();
        return;
    }
    const auto& info = registry_->info(name);
    description_->setText(QString::fromStdString(info.description) + " [" +
                          QFileInfo(QString::fromStdString(info.origin)).fileName() + "]");
    form_->setSpecs(info.params);
    scroll_->verticalScrollBar()->setValue(0);
    if (pending_) updatePending();
}

run::MapConfig FilterPanel::config(run::MapConfig base) const {
    base.filter = filter_->currentText().toStdString();
    base.particles = static_cast<std::size_t>(particles_->value());
    base.seed = static_cast<std::uint64_t>(seed_->value());
    base.params.clear();
    const ParamSet shown = params();
    for (const auto& [name, value] : shown.values())
        base.params.push_back({name, toText(value), "filter.params." + name});
    return base;
}

ParamSet FilterPanel::params() const { return form_->values(); }

run::MapConfig FilterPanel::compareConfig(run::MapConfig base) const {
    base.filter = compare_filter_->currentText().toStdString();
    base.particles = static_cast<std::size_t>(particles_->value());
    base.seed = static_cast<std::uint64_t>(seed_->value());
    base.params.clear();
    return base;
}

void FilterPanel::showConfig(const run::MapConfig& config) {
    const ParamSet values = config.resolveParams(registry_->filterParams(config.filter));
    selectFilter(QString::fromStdString(config.filter));
    particles_->setValue(static_cast<int>(config.particles));
    seed_->setValue(static_cast<int>(config.seed));
    form_->setValues(values);
}

bool FilterPanel::selectFilter(const QString& name) {
    const int i = filter_->findText(name);
    if (i < 0) return false;
    filter_->setCurrentIndex(i);
    return true;
}

bool FilterPanel::selectCompareFilter(const QString& name) {
    const int i = compare_filter_->findText(name);
    if (i < 0) return false;
    compare_filter_->setCurrentIndex(i);
    return true;
}

void FilterPanel::setParticles(int n) { particles_->setValue(n); }
void FilterPanel::setSeed(int seed) { seed_->setValue(seed); }
QString FilterPanel::filterName() const { return filter_->currentText(); }

}  // namespace rbpf::gui
