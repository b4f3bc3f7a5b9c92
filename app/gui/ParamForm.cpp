#include "ParamForm.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QRegularExpression>
#include <QSpinBox>

#include <algorithm>
#include <climits>
#include <cmath>

namespace rbpf::gui {

namespace {
double clampBound(double v, double fallback) {
    return std::isfinite(v) && std::abs(v) < 1e12 ? v : fallback;
}

double asDouble(const ParamValue& v) {
    if (const auto* d = std::get_if<double>(&v)) return *d;
    if (const auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
    if (const auto* b = std::get_if<bool>(&v)) return *b ? 1.0 : 0.0;
    return 0.0;
}

QString asText(const ParamValue& v) { return QString::fromStdString(toText(v)); }

/// A spin box that keeps and shows a double exactly: its text is the shortest that reads back as
/// the same double (scientific notation accepted), so a default such as 1e-09 or 0.0572958 is
/// run as it is, not rounded to a few decimals.
class ExactDoubleSpinBox : public QDoubleSpinBox {
   public:
    explicit ExactDoubleSpinBox(QWidget* parent) : QDoubleSpinBox(parent) {
        setDecimals(kMaxDecimals);  // no rounding of the value itself
        connect(this, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
                [this] { updateGeometry(); });
    }
    // Wide enough for the value shown, whole (Qt sizes a spin box by its range's ends).
    QSize sizeHint() const override { return fitted(QDoubleSpinBox::sizeHint()); }
    QSize minimumSizeHint() const override { return fitted(QDoubleSpinBox::minimumSizeHint()); }
    QString textFromValue(double v) const override { return shortest(v); }
    double valueFromText(const QString& text) const override { return text.toDouble(); }
    QValidator::State validate(QString& text, int& /*pos*/) const override {
        bool ok = false;
        const double v = text.toDouble(&ok);
        if (ok)
            return v >= minimum() && v <= maximum() ? QValidator::Acceptable
                                                    : QValidator::Intermediate;
        static const QRegularExpression partial("^[+-]?[0-9]*\\.?[0-9]*([eE][+-]?[0-9]*)?$");
        return partial.match(text).hasMatch() ? QValidator::Intermediate : QValidator::Invalid;
    }
    static QString shortest(double v) {
        return QString::number(v, 'g', QLocale::FloatingPointShortest);
    }

   private:
    QSize fitted(QSize size) const {
        const int arrows_and_frame = 40;
        size.setWidth(
            std::max(size.width(),
                     fontMetrics().horizontalAdvance(textFromValue(value())) + arrows_and_frame));
        return size;
    }

    static constexpr int kMaxDecimals = 323;  // Qt's limit: DBL_MAX_10_EXP + DBL_DIG
};
}  // namespace

ParamForm::ParamForm(QWidget* parent) : QWidget(parent) {
    layout_ = new QFormLayout(this);
    layout_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    // A row whose name and value do not both fit puts the value under its name, so no value is
    // cut off (mrpt-rbpf's "MappingApplication", "pfOptimalProposal" in a narrow panel).
    layout_->setRowWrapPolicy(QFormLayout::WrapLongRows);
}

void ParamForm::setSpecs(const std::vector<ParamSpec>& specs) {
    while (layout_->rowCount() > 0) layout_->removeRow(0);
    editors_.clear();
    specs_ = specs;
    for (const ParamSpec& s : specs_) {
        QWidget* editor = nullptr;
        switch (s.type) {
            case ParamSpec::Type::Bool: {
                auto* box = new QCheckBox(this);
                box->setChecked(asDouble(s.default_value) != 0.0);
                connect(box, &QCheckBox::toggled, this, &ParamForm::edited);
                editor = box;
                break;
            }
            case ParamSpec::Type::Int: {
                auto* box = new QSpinBox(this);
                box->setRange(static_cast<int>(std::max<double>(INT_MIN, clampBound(s.min, -1e9))),
                              static_cast<int>(std::min<double>(INT_MAX, clampBound(s.max, 1e9))));
                box->setValue(static_cast<int>(asDouble(s.default_value)));
                connect(box, qOverload<int>(&QSpinBox::valueChanged), this, &ParamForm::edited);
                editor = box;
                break;
            }
            case ParamSpec::Type::Double: {
                auto* box = new ExactDoubleSpinBox(this);
                const double def = asDouble(s.default_value);
                box->setRange(clampBound(s.min, -1e9), clampBound(s.max, 1e9));
                box->setSingleStep(
                    def != 0.0 ? std::pow(10.0, std::floor(std::log10(std::abs(def)))) / 10.0
                               : 0.01);
                box->setValue(def);
                connect(box, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
                        &ParamForm::edited);
                editor = box;
                break;
            }
            case ParamSpec::Type::Enum: {
                auto* box = new QComboBox(this);
                for (const auto& c : s.choices) box->addItem(QString::fromStdString(c));
                box->setCurrentText(asText(s.default_value));
                box->setSizeAdjustPolicy(QComboBox::AdjustToContents);
                box->setMinimumWidth(box->sizeHint().width());  // the longest choice, whole
                connect(box, &QComboBox::currentTextChanged, this, &ParamForm::edited);
                editor = box;
                break;
            }
            case ParamSpec::Type::String: {
                auto* line = new QLineEdit(asText(s.default_value), this);
                // Wide enough for the default, whole (a value typed longer scrolls in it).
                line->setMinimumWidth(
                    std::max(80, line->fontMetrics().horizontalAdvance(line->text()) + 16));
                connect(line, &QLineEdit::textChanged, this, &ParamForm::edited);
                editor = line;
                break;
            }
        }
        editor->setObjectName(QString::fromStdString(s.name));
        const QString tip =
            QString::fromStdString(s.description + " (default " + toText(s.default_value) + ")");
        editor->setToolTip(tip);
        auto* label = new QLabel(QString::fromStdString(s.name), this);
        label->setToolTip(tip);
        layout_->addRow(label, editor);
        editors_.push_back(editor);
    }
    layout_->activate();
    updateGeometry();
}

QString ParamForm::fieldText(std::size_t i) const {
    if (auto* b = qobject_cast<QCheckBox*>(editors_[i])) return b->isChecked() ? "true" : "false";
    if (auto* n = qobject_cast<QSpinBox*>(editors_[i])) return QString::number(n->value());
    if (auto* d = qobject_cast<QDoubleSpinBox*>(editors_[i]))
        return ExactDoubleSpinBox::shortest(d->value());
    if (auto* c = qobject_cast<QComboBox*>(editors_[i])) return c->currentText();
    if (auto* l = qobject_cast<QLineEdit*>(editors_[i])) return l->text();
    return {};
}

QString ParamForm::shownText() const {
    QString text;
    for (std::size_t i = 0; i < specs_.size(); ++i)
        text += QString::fromStdString(specs_[i].name) + "=" + fieldText(i) + "\n";
    return text;
}

ParamSet ParamForm::values() const {
    ParamSet set(specs_);
    for (std::size_t i = 0; i < specs_.size(); ++i)
        set.setFromText(specs_[i].name, fieldText(i).toStdString(),
                        "filter.params." + specs_[i].name);
    return set;
}

void ParamForm::setValues(const ParamSet& values) {
    for (std::size_t i = 0; i < specs_.size(); ++i) {
        const auto it = values.values().find(specs_[i].name);
        if (it == values.values().end()) continue;
        const ParamValue& v = it->second;
        if (auto* b = qobject_cast<QCheckBox*>(editors_[i]); b && std::holds_alternative<bool>(v))
            b->setChecked(std::get<bool>(v));
        else if (auto* n = qobject_cast<QSpinBox*>(editors_[i]);
                 n && std::holds_alternative<std::int64_t>(v))
            n->setValue(static_cast<int>(std::get<std::int64_t>(v)));
        else if (auto* d = qobject_cast<QDoubleSpinBox*>(editors_[i]);
                 d && std::holds_alternative<double>(v))
            d->setValue(std::get<double>(v));
        else if (auto* c = qobject_cast<QComboBox*>(editors_[i]);
                 c && std::holds_alternative<std::string>(v))
            c->setCurrentText(QString::fromStdString(std::get<std::string>(v)));
        else if (auto* l = qobject_cast<QLineEdit*>(editors_[i]);
                 l && std::holds_alternative<std::string>(v))
            l->setText(QString::fromStdString(std::get<std::string>(v)));
    }
}

QWidget* ParamForm::editor(const QString& name) const {
    for (QWidget* e : editors_)
        if (e->objectName() == name) return e;
    return nullptr;
}

}  // namespace rbpf::gui
