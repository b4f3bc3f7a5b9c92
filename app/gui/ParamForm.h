#pragma once

// A form generated from a filter's ParamSpecs: a spin box, check box or combo box per
// parameter, with its default, range and description (tooltip).

#include <rbpf/core/Params.h>

#include <QWidget>

#include <vector>

class QFormLayout;

namespace rbpf::gui {

class ParamForm : public QWidget {
    Q_OBJECT
   public:
    explicit ParamForm(QWidget* parent = nullptr);

    /// Rebuilds the form for `specs`, every field at its default.
    void setSpecs(const std::vector<ParamSpec>& specs);
    /// The values shown, validated against the specs. Throws ConfigError naming the key.
    ParamSet values() const;
    /// Shows `values` (names not in the form are ignored).
    void setValues(const ParamSet& values);
    /// The editor of parameter `name`, or nullptr (tests use it).
    QWidget* editor(const QString& name) const;
    /// Every field's text as shown, "name=value" lines (no validation): to tell an edit.
    QString shownText() const;

   signals:
    /// A field was changed by the user or by setValues.
    void edited();

   private:
    /// Field i's text as shown.
    QString fieldText(std::size_t i) const;

    std::vector<ParamSpec> specs_;
    std::vector<QWidget*> editors_;
    QFormLayout* layout_ = nullptr;
};

}  // namespace rbpf::gui
