#pragma once

// Live scoring against ground truth: ATE (after SE(2) alignment) and the Kummerle relative
// error of the best particle's path, from a reference trajectory and a relations file.

#include <rbpf/core/Pose2.h>
#include <rbpf/eval/Ate.h>
#include <rbpf/eval/RelativeError.h>
#include <rbpf/eval/TrajectoryIO.h>

#include <QString>
#include <QWidget>

#include <optional>
#include <vector>

namespace rbpf::gui {

class WrappingLabel;

class ScorePanel : public QWidget {
    Q_OBJECT
   public:
    explicit ScorePanel(QWidget* parent = nullptr);

    /// Read with eval::readTrajectory / readRelations; they throw IoError naming file and line.
    void loadReference(const QString& path);
    void loadRelations(const QString& path);
    /// A reference that is not a file (a simulated live session's ground truth, as it grows),
    /// shown as `name`.
    void setReference(std::vector<TimedPose> reference, const QString& name);
    void clear();
    bool hasReference() const { return !reference_.empty(); }
    const std::vector<TimedPose>& reference() const { return reference_; }

    /// Scores `estimate` (the best path) and shows the figures.
    void score(const std::vector<TimedPose>& estimate);
    /// The reference expressed in the estimate's (map) frame by the last ATE alignment.
    std::vector<TimedPose> alignedReference() const;
    const std::optional<eval::AteResult>& ate() const { return ate_; }
    const std::optional<eval::RelativeErrorResult>& relative() const { return relative_; }
    QString text() const;

   private:
    std::vector<TimedPose> reference_;
    std::vector<eval::Relation> relations_;
    QString reference_path_, relations_path_;
    QString
        reference_name_;  ///< what the reference is (its file's name, or what setReference said)
    std::optional<eval::AteResult> ate_;
    std::optional<eval::RelativeErrorResult> relative_;
    WrappingLabel* label_ = nullptr;
};

}  // namespace rbpf::gui
