// The rbpf-studio executable itself: `rbpf-studio LOG` opens the log (checked through
// --run-steps/--screenshot), a bad log exits non-zero naming the file, bad options are refused.
#include "GuiTestSupport.h"

#include <QFile>
#include <QImage>
#include <QProcess>
#include <QProcessEnvironment>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <gtest/gtest.h>

namespace {

struct StudioRun {
    int exit_code = -1;
    QString out, err;
};

// Runs rbpf-studio with its settings in `config_home` (so no earlier run's speed applies), and
// `extra` added to the environment.
StudioRun studio(const QStringList& args, const QString& config_home,
                 const QProcessEnvironment& extra = {}) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("XDG_CONFIG_HOME", config_home);
    env.insert("RBPF_PLUGIN_PATH", "");
    env.insert(extra);
    p.setProcessEnvironment(env);
    p.start(RBPF_STUDIO_EXE, args);
    StudioRun r;
    if (!p.waitForFinished(120000)) {
        p.kill();
        p.waitForFinished();
        r.err = "timed out";
        return r;
    }
    r.exit_code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

// Runs rbpf-studio with no display at all (a packaging script, a server).
StudioRun studioWithoutDisplay(const QStringList& args) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove("DISPLAY");
    env.remove("QT_QPA_PLATFORM");
    p.setProcessEnvironment(env);
    p.start(RBPF_STUDIO_EXE, args);
    StudioRun r;
    if (!p.waitForFinished(20000)) return r;
    r.exit_code = p.exitCode();
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

}  // namespace

TEST(StudioCommandLine, OpensTheLogGivenOnTheCommandLine) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString shot = dir.filePath("studio.png");
    const StudioRun r =
        studio({rbpf::gui::test::dataset("aces.clf.gz"), "--run-steps", "5", "--screenshot", shot},
               dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.err.toStdString();
    EXPECT_EQ(r.out.trimmed(), shot);
    const QImage image(shot);
    ASSERT_FALSE(image.isNull());
    EXPECT_GT(image.width(), 400);
    EXPECT_GT(image.height(), 300);
}

// On a German or French desktop QApplication hands the C library a decimal-comma locale: the
// filter panel's numbers (the first to be read, 0.05 m cells) and the log's must still read as
// numbers.
TEST(StudioCommandLine, OpensTheLogInADecimalCommaLocale) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    // The locale is built here (Debian's `locales` package holds its source), so the test needs
    // none installed.
    QProcess def;
    def.start("localedef", {"-c", "-i", "de_DE", "-f", "UTF-8", dir.filePath("de_DE.UTF-8")});
    ASSERT_TRUE(def.waitForFinished(60000));
    ASSERT_TRUE(QFile::exists(dir.filePath("de_DE.UTF-8/LC_NUMERIC")))
        << "localedef could not build de_DE (is the locales package installed?): "
        << def.readAllStandardError().toStdString();
    QProcessEnvironment comma;
    comma.insert("LOCPATH", dir.path());
    comma.insert("LC_ALL", "de_DE.UTF-8");
    const QString shot = dir.filePath("studio.png");
    const StudioRun r =
        studio({rbpf::gui::test::dataset("aces.clf.gz"), "--run-steps", "5", "--screenshot", shot},
               dir.path(), comma);
    ASSERT_EQ(r.exit_code, 0) << r.err.toStdString();
    EXPECT_EQ(r.out.trimmed(), shot);
    EXPECT_FALSE(QImage(shot).isNull());
}

TEST(StudioCommandLine, VersionIsPrinted) {
    QTemporaryDir dir;
    const StudioRun r = studio({"--version"}, dir.path());
    EXPECT_EQ(r.exit_code, 0) << r.err.toStdString();
    // Also with no display at all.
    const StudioRun bare = studioWithoutDisplay({"--version"});
    EXPECT_EQ(bare.exit_code, 0) << bare.err.toStdString();
    EXPECT_EQ(bare.out.trimmed(), r.out.trimmed());
    EXPECT_TRUE(
        r.out.trimmed().contains(QRegularExpression("^rbpf-studio [0-9]+\\.[0-9]+\\.[0-9]+$")))
        << r.out.toStdString();
}

// --help too works with no display (the man page and a packaging check read it).
TEST(StudioCommandLine, HelpIsPrintedWithoutADisplay) {
    const StudioRun r = studioWithoutDisplay({"--help"});
    EXPECT_EQ(r.exit_code, 0) << r.err.toStdString();
    for (const char* option : {"--config", "--plugin-path", "--run-steps", "--screenshot"})
        EXPECT_TRUE(r.out.contains(option)) << option << " in " << r.out.toStdString();
}

TEST(StudioCommandLine, BadLogAndBadOptionsExitNonZero) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString missing = dir.filePath("no-such-log.clf");
    const StudioRun r = studio({missing, "--screenshot", dir.filePath("x.png")}, dir.path());
    EXPECT_EQ(r.exit_code, 2) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("no-such-log.clf")) << r.err.toStdString();
    const StudioRun bad =
        studio({missing, "--run-steps", "many", "--screenshot", "x.png"}, dir.path());
    EXPECT_EQ(bad.exit_code, 1);
    EXPECT_TRUE(bad.err.contains("--run-steps")) << bad.err.toStdString();
}

// --config is the file `rbpf map --config` reads: its source options apply to the log opened
// (strict: the odometry jump is refused, naming its line, where it is otherwise dropped with a
// warning), its filter settings fill the Filter panel; a bad key exits 2 naming it.
TEST(StudioCommandLine, AMapConfigAppliesItsSourceAndFilterSettings) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString log = dir.filePath("aces-jump.clf");
    const int jump = rbpf::gui::test::writeAcesWithOdometryJump(log);
    ASSERT_GT(jump, 0);
    const auto write = [&](const QString& name, const char* text) {
        QFile f(dir.filePath(name));
        EXPECT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(text);
        return f.fileName();
    };
    const QString shot = dir.filePath("x.png");
    const StudioRun plain = studio({log, "--run-steps", "3", "--screenshot", shot}, dir.path());
    EXPECT_EQ(plain.exit_code, 0) << plain.err.toStdString();

    const QString strict = write("strict.yaml", "source: {strict: true}\nfilter: {name: basic}\n");
    const StudioRun r =
        studio({log, "--config", strict, "--run-steps", "3", "--screenshot", shot}, dir.path());
    EXPECT_EQ(r.exit_code, 2) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QString("aces-jump.clf:%1").arg(jump))) << r.err.toStdString();

    const QString bad = write("bad.yaml", "filter: {name: basic, partikles: 3}\n");
    const StudioRun b =
        studio({log, "--config", bad, "--run-steps", "3", "--screenshot", shot}, dir.path());
    EXPECT_EQ(b.exit_code, 2) << b.err.toStdString();
    EXPECT_TRUE(b.err.contains("partikles")) << b.err.toStdString();
}
