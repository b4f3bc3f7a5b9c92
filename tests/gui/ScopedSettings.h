#pragma once

// QSettings pointed at a temporary folder for one test, the application's names restored after.

#include "GuiTestSupport.h"

#include <QCoreApplication>
#include <QSettings>
#include <QString>

namespace rbpf::gui::test {

/// Points QSettings at a temporary folder for one test and restores the names afterwards.
class ScopedSettings {
   public:
    explicit ScopedSettings(const QString& dir) {
        app();
        org_ = QCoreApplication::organizationName();
        name_ = QCoreApplication::applicationName();
        QCoreApplication::setOrganizationName("rbpf-studio-test");
        QCoreApplication::setApplicationName("gui_tests");
        QSettings::setDefaultFormat(QSettings::IniFormat);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir);
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, dir);
        QSettings().clear();
    }
    ~ScopedSettings() {
        QCoreApplication::setOrganizationName(org_);
        QCoreApplication::setApplicationName(name_);
    }
    QString file() const { return QSettings().fileName(); }

   private:
    QString org_, name_;
};

}  // namespace rbpf::gui::test
