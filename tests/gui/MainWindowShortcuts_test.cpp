// Every keyboard shortcut of the main window runs one action: two actions on one key make Qt
// print "Ambiguous shortcut overload" and run neither (issue 24, bug 1).
#include "WindowDriver.h"

#include <QAction>
#include <QMap>
#include <QMenu>
#include <QShortcut>

#include <gtest/gtest.h>

using namespace rbpf::gui;

TEST(MainWindowShortcutsTest, NoTwoActionsShareAShortcut) {
    auto w = test::showWindow();
    QMap<QString, QStringList> owners;  // key sequence -> the actions and shortcuts bound to it
    for (const QAction* a : w->findChildren<QAction*>())
        for (const QKeySequence& k : a->shortcuts()) owners[k.toString()] << a->text().remove('&');
    for (const QShortcut* s : w->findChildren<QShortcut*>())
        owners[s->key().toString()] << "QShortcut " + s->objectName();
    EXPECT_GE(owners.size(), 10);  // the File, Run, View and Live menus' keys are all seen
    for (auto it = owners.cbegin(); it != owners.cend(); ++it)
        EXPECT_EQ(it.value().size(), 1)
            << it.key().toStdString() << " is bound to " << it.value().join(", ").toStdString();
    // docs/LIVE.md documents Ctrl+T for Live > Stop live session.
    ASSERT_TRUE(owners.contains("Ctrl+T"));
    EXPECT_EQ(owners["Ctrl+T"], QStringList{"Stop live session"});
    EXPECT_EQ(owners["Ctrl+Shift+T"], QStringList{"Export trajectory..."});
    for (QMenu* menu : w->findChildren<QMenu*>()) {
        if (menu->title() != "&File") continue;
        menu->adjustSize();
        test::screenshot(menu, "file_menu_shortcuts");
    }
}
