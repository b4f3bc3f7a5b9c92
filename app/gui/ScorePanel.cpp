#include "ScorePanel.h"

#include "WrappingLabel.h"

#include <QFileInfo>
#include <QVBoxLayout>

namespace rbpf::gui {

ScorePanel::ScorePanel(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    label_ = new WrappingLabel(this);
    label_->setObjectName("scoreText");
    layout->addWidget(label_);
    label_->setText(text());
}

void ScorePanel::loadReference(const QString& path) {
    reference_ = eval::readTrajectory(path.toStdString());
    reference_path_ = path;
    reference_name_ = QFileInfo(path).fileName();
    ate_.reset();
    label_->setText(text());
}

void ScorePanel::setReference(std::vector<TimedPose> reference, const QString& name) {
    reference_ = std::move(reference);
    reference_path_.clear();
    reference_name_ = name;
    label_->setText(text());
}

void ScorePanel::loadRelations(const QString& path) {
    relations_ = eval::readRelations(path.toStdString());
    relations_path_ = path;
    relative_.reset();
    label_->setText(text());
}

void ScorePanel::clear() {
    reference_.clear();
    relations_.clear();
    reference_path_.clear();
    reference_name_.clear();
    relations_path_.clear();
    ate_.reset();
    relative_.reset();
    label_->setText(text());
}

void ScorePanel::score(const std::vector<TimedPose>& estimate) {
    if (!reference_.empty()) ate_ = eval::computeAte(estimate, reference_);
    if (!relations_.empty()) relative_ = eval::computeRelativeError(estimate, relations_);
    label_->setText(text());
}

std::vector<TimedPose> ScorePanel::alignedReference() const {
    // computeAte's alignment maps the estimate onto the reference; its inverse brings the
    // reference into the map frame where the view draws.
    std::vector<TimedPose> out;
    if (!ate_ || ate_->matched == 0) return out;
    const Pose2 inv = ate_->alignment.inverse();
    out.reserve(reference_.size());
    for (const auto& p : reference_) out.push_back({p.t, inv.oplus(p.pose)});
    return out;
}

QString ScorePanel::text() const {
    QString t;
    if (reference_.empty()) {
        t += tr("No reference trajectory (File > Load reference).\n");
    } else {
        t += tr("Reference: %1 (%2 poses)\n").arg(reference_name_).arg(reference_.size());
        if (ate_ && ate_->matched > 0) {
            t += tr("ATE RMSE %1 m  mean %2 m  max %3 m  (%4 matched, %5 unmatched)\n")
                     .arg(ate_->rmse, 0, 'f', 3)
                     .arg(ate_->mean, 0, 'f', 3)
                     .arg(ate_->max, 0, 'f', 3)
                     .arg(ate_->matched)
                     .arg(ate_->unmatched);
            if (ate_->pairing() == eval::Pairing::Order)
                t += tr("Paired by scan order: %1 reference poses share a timestamp\n")
                         .arg(ate_->reference_repeats);
        } else {
            t += tr("ATE: no estimate pose matched yet\n");
        }
    }
    if (relations_.empty()) {
        t += tr("No relations (File > Load relations).");
    } else {
        t += tr("Relations: %1 (%2)\n")
                 .arg(QFileInfo(relations_path_).fileName())
                 .arg(relations_.size());
        if (relative_ && relative_->count > 0) {
            t += tr("Relative error: %1 +- %2 m, %3 +- %4 deg (%5 evaluated)")
                     .arg(relative_->translation_mean, 0, 'f', 3)
                     .arg(relative_->translation_std, 0, 'f', 3)
                     .arg(relative_->rotation_mean_deg, 0, 'f', 2)
                     .arg(relative_->rotation_std_deg, 0, 'f', 2)
                     .arg(relative_->count);
            if (relative_->ambiguous > 0)
                t += tr("; %1 not scored (their timestamps are shared by several poses)")
                         .arg(relative_->ambiguous);
        } else if (relative_ && relative_->ambiguous > 0) {
            t += tr("Relative error: none can be scored: %1 relations name timestamps that "
                    "several poses share")
                     .arg(relative_->ambiguous);
        } else {
            t += tr("Relative error: no relation covered yet");
        }
    }
    return t;
}

}  // namespace rbpf::gui
