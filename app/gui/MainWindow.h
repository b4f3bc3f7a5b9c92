#pragma once

// The RBPF Studio main window: opens a log, drives a SessionWorker in its own thread through
// queued calls, shows its frames (map view, plots, inspector, scores) and exports results with
// the library's writers. It holds no SLAM logic.

#include "Frame.h"
#include "SessionWorker.h"

#include <rbpf/plugin/FilterRegistry.h>

#include <QMainWindow>
#include <QStringList>

#include <optional>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

class QAction;
class QComboBox;
class QLabel;
class QMenu;
class QPlainTextEdit;
class QScrollArea;
class QSlider;
class QSplitter;
class QThread;
class QTimer;
class QToolButton;

namespace rbpf::live {
struct LiveConfig;
class LiveSession;
}  // namespace rbpf::live

namespace rbpf::gui {

class FilterPanel;
class MapView;
class PlotPanel;
class ScorePanel;
class TeleopPad;
class WrappingLabel;

struct MainWindowOptions {
    std::vector<std::string> plugin_paths;  ///< searched before RBPF_PLUGIN_PATH and the default
    bool use_settings = true;               ///< read and write QSettings (tests turn it off)
    std::size_t checkpoint_every = 50;      ///< Steps between engine checkpoints
    /// Where live sessions are saved (a new timestamped folder each); empty: the setting
    /// live/outputRoot, else ~/rbpf-live.
    QString live_output_root;
    /// What every log is read and mapped with, but for the filter panel's settings (source and
    /// output options): rbpf-studio --config, the file `rbpf map --config` reads.
    run::MapConfig map;
};

class MainWindow : public QMainWindow {
    Q_OBJECT
   public:
    explicit MainWindow(const MainWindowOptions& options = {}, QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Opens `path` (asynchronously; errors appear in a dialog). Also loads `<base>.ref.txt`
    /// and `<base>.relations` next to it when they exist.
    void openLog(const QString& path);
    /// File > Open session: the session file's log, at the step it was saved, with its filter
    /// settings in the filter panel (asynchronously; errors in a dialog).
    void openSession(const QString& path);
    /// File > Save session: the run as it stands, to `path` (asynchronously; errors in a
    /// dialog, done: sessionSaved()).
    void saveSession(const QString& path);
    void play();
    void pause();
    void togglePlay();
    void stepOnce();
    void stepBack();
    void seekTo(std::size_t steps);
    void runTo(std::size_t steps);
    /// Restarts the run with the filter panel's settings.
    void restartSession();
    void startCompare();
    /// Real-time factor; <= 0: as fast as possible.
    void setSpeed(double factor);

    /// Exports with the library's writers; false (and a dialog) on failure.
    bool exportMapPng(const QString& path);
    bool exportMapPgmYaml(const QString& pgm_path);
    bool exportTrajectory(const QString& path);
    bool exportScreenshot(const QString& path);
    /// The shown frame's map as MRPT's grid (converted from its tiles), or null.
    std::shared_ptr<const map::GridCells> shownMap() const;
    void loadReference(const QString& path);
    void loadRelations(const QString& path);

    /// Live (MainWindowLive.cpp): starts a session in the worker (errors in a dialog), the
    /// filter panel's filter mapping it; teleoperation is on while it runs.
    void startLive(const live::LiveConfig& config);
    void startSimulatedRobot();
    /// Reads a live YAML config (the `rbpf live` format) and starts it.
    void connectRobot(const QString& config_path);
    void driveTour();
    /// Ends the session: what was received is mapped, then the folder is written.
    void stopLive();
    const std::shared_ptr<live::LiveSession>& liveSession() const { return live_; }
    bool liveStarting() const { return live_starting_; }
    QString lastLiveFolder() const { return last_live_dir_; }
    TeleopPad* teleopPad() const { return teleop_; }

    // Read access for tests and the status bar.
    const FramePtr& lastFrame() const { return last_frame_; }
    std::size_t processedSteps() const { return last_frame_ ? last_frame_->processed : 0; }
    quint64 framesShown() const { return frames_shown_; }
    bool isPlaying() const { return playing_; }
    QString currentLog() const { return log_path_; }
    const QStringList& recentFiles() const { return recent_; }
    QString summaryText() const;
    MapView* mapView() const { return map_view_; }
    MapView* compareView() const { return compare_view_; }
    PlotPanel* plotPanel() const { return plots_; }
    FilterPanel* filterPanel() const { return filter_panel_; }
    ScorePanel* scorePanel() const { return scores_; }
    const FramePtr& lastCompareFrame() const { return compare_frame_; }
    QString inspectorText() const;
    const plugin::FilterRegistry& registry() const { return *registry_; }

   signals:
    /// A frame was shown (tests wait on it).
    void frameShown();
    void errorShown(const QString& message);
    void liveFinished(const QString& dir, const QString& message);
    void sessionSaved(const QString& path, quint64 steps);

   protected:
    void dragEnterEvent(class QDragEnterEvent* event) override;
    void dropEvent(class QDropEvent* event) override;
    void closeEvent(class QCloseEvent* event) override;

   private:
    void buildActions();
    void buildDocks();
    /// `content` in a scroll area: a dock's content whose minimum size (charts, the teleop pad,
    /// long text) must not make the window larger than a laptop's screen.
    QScrollArea* scrollable(QWidget* content);
    void buildTransport();
    void buildLive();
    void updateLiveActions();
    void updateLiveStatus();
    QString newLiveFolder() const;
    void onLiveStarted(std::shared_ptr<live::LiveSession> session);
    void onLiveFinished(const QString& dir, const QString& message);
    void onLiveFailed();
    /// Ends the comparison: no second view, frame or result is left of it.
    void stopCompare();
    /// A new log or live session: no frame, plots, scores, reference or inspected particle
    /// of the old one.
    void clearViewsForNewLog();
    /// No particle inspected: a restart or a new log numbers its particles anew.
    void clearInspector();
    void endLiveForShutdown();
    void onFrame(const FramePtr& frame);
    void onCompareFrame(const FramePtr& frame);
    void onLogOpened(const QString& path, const QString& summary, quint64 scans,
                     std::shared_ptr<run::StepCache> cache, quint64 session);
    void onSessionOpened(const QString& path, const run::MapConfig& config, quint64 steps);
    void onParticleClicked(int index);
    /// An input warning of the open log: counted in the status bar, listed in the Log summary.
    void onInputWarning(const QString& message);
    void showError(const QString& message);
    void updateStatus();
    /// "step K / N   t = T s" of the last frame (N: the log's scans, "live" while recording).
    void updateStepLabel();
    void updateRecentMenu();
    void addRecent(const QString& path);
    /// Opens a recent entry; one whose file is gone gets a dialog and leaves the list.
    void openRecent(const QString& path);
    void updateThreshold();
    /// A save dialog in exportFolder(); a name typed without a suffix gets `suffix`.
    /// A Save dialog in exportFolder(), its name field filled in with the log's name and `what`
    /// ("aces-step-120-map.png"); a name typed without a suffix gets `what`'s.
    QString askSavePath(const QString& title, const QString& filter, const QString& what);
    /// The folder exports are proposed in: the last export's, the log's, Documents or home,
    /// the first writable one.
    QString exportFolder() const;

    MainWindowOptions options_;
    std::shared_ptr<const plugin::FilterRegistry> registry_;
    QThread* thread_ = nullptr;
    SessionWorker* worker_ = nullptr;  ///< lives in thread_; deleted on thread finish
    QThread* compare_thread_ = nullptr;
    SessionWorker* compare_worker_ = nullptr;
    std::shared_ptr<run::StepCache> cache_;

    MapView* map_view_ = nullptr;
    MapView* compare_view_ = nullptr;
    QSplitter* views_ = nullptr;
    PlotPanel* plots_ = nullptr;
    FilterPanel* filter_panel_ = nullptr;
    ScorePanel* scores_ = nullptr;
    QPlainTextEdit* summary_ = nullptr;
    WrappingLabel* inspector_ = nullptr;  ///< in a scroll area
    WrappingLabel* compare_label_ = nullptr;
    QSlider* slider_ = nullptr;
    QLabel* step_label_ = nullptr;
    QComboBox* speed_ = nullptr;
    QAction* play_action_ = nullptr;
    QMenu* recent_menu_ = nullptr;
    QLabel* status_cursor_ = nullptr;
    QLabel* status_run_ = nullptr;
    TeleopPad* teleop_ = nullptr;
    QAction* start_sim_action_ = nullptr;
    QAction* connect_action_ = nullptr;
    QAction* tour_action_ = nullptr;
    QAction* stop_live_action_ = nullptr;
    QTimer* live_status_ = nullptr;
    std::shared_ptr<live::LiveSession> live_;
    bool live_starting_ = false;
    QString live_dir_, last_live_dir_;

    QString log_path_;
    quint64 total_scans_ = 0;
    FramePtr last_frame_;
    FramePtr compare_frame_;
    std::optional<std::size_t> inspected_;
    bool playing_ = false;
    quint64 frames_shown_ = 0;
    quint64 session_ = 0;  ///< id of the current main run; frames of other runs are dropped
    /// The last id handed out: an open takes one but the run becomes current only when the log
    /// has been read (a failed open leaves the old log running and shown).
    quint64 next_session_ = 0;
    quint64 compare_session_ = 0;  ///< id of the comparison run; frames of older ones dropped
    std::optional<std::size_t> seeking_to_;
    int input_warnings_ = 0;  ///< of the open log
    QString log_summary_;  ///< the Log summary's text before any input warning  ///< a seek asked
                           ///< for and not done yet
    qint64 last_score_ms_ = 0;
    QStringList recent_;
    double rate_window_start_s_ = 0.0;
    std::size_t rate_window_steps_ = 0;
    double scans_per_s_ = 0.0;
};

}  // namespace rbpf::gui
