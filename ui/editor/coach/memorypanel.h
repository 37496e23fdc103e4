// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QDir>
#include <QMessageBox>
#include <QWidget>

#include <functional>

class QComboBox;
class QLabel;
class QTableWidget;

namespace sc {

class CertaintyChart;
class CoachSession;

/// The Coach's memory: one file per opponent, named from the opponent's
/// name as `coach live --memory-dir` names it (memoryFileNameForTeam());
/// load, save (merged with what other writers saved meanwhile, atomic),
/// reset; the records in a table, and for the selected record how sure the
/// Coach is of it.
///
/// The memory follows the chosen opponent (the profile in the panel's
/// header, the opponent's team name in Live mode): choosing one loads its
/// file, and every outcome learnt is saved into it at once (a locked, merged,
/// atomic save), so that quitting loses nothing. A memory with no opponent
/// to name its file is asked about before it is replaced or the window closes.
class MemoryPanel : public QWidget
{
    Q_OBJECT
public:
    explicit MemoryPanel(CoachSession *session, QWidget *parent = nullptr);

    /// Asked whether to save a memory that is not saved: Save, Discard or Cancel.
    using UnsavedPrompt = std::function<QMessageBox::StandardButton(const QString &opponent)>;

    /// Where the per-opponent memories live: the folder the coach chose
    /// once (QSettings `coach/memoryDirectory`), else the application data
    /// directory's `memories`; SC_MEMORY_DIR overrides both.
    void setDirectory(const QString &directory);
    /// Sets the folder and remembers it for the next start.
    void chooseDirectory(const QString &directory);
    QString directory() const { return mDirectory; }
    /// The file of the opponent named @p name (trimmed), or the file the
    /// opponent list shows as @p name.
    QString fileFor(const QString &name) const;

    /// Switches to opponent @p name and loads its memory (missing = empty).
    bool selectOpponent(const QString &name, QString *error = nullptr);
    /// The memory follows the opponent chosen elsewhere: settles the
    /// memory shown (maybeSave()), then loads @p name's. False when the coach
    /// cancelled or the load failed; an empty name or the opponent shown
    /// already changes nothing.
    bool followOpponent(const QString &name);
    bool save(QString *error = nullptr);
    void reset();
    /// True when nothing learnt is unsaved, or the coach saved it or let it
    /// go; false when the coach cancelled (or the save failed).
    bool maybeSave();
    void setUnsavedPrompt(UnsavedPrompt prompt) { mPrompt = std::move(prompt); }

    QTableWidget *table() const { return mTable; }
    CertaintyChart *chart() const { return mChart; }
    QComboBox *opponentBox() const { return mOpponent; }

private:
    /// The line under the buttons, shown once it has something to say.
    void setFileText(const QString &text);
    /// After an outcome was learnt: into the opponent's file at once.
    void autosave();
    QMessageBox::StandardButton askUnsaved(const QString &opponent);
    void refreshTable();
    void refreshOpponents();
    void showSelected();

    CoachSession *mSession;
    QString mDirectory;
    QComboBox *mOpponent = nullptr;
    QLabel *mFile = nullptr;
    QTableWidget *mTable = nullptr;
    CertaintyChart *mChart = nullptr;
    UnsavedPrompt mPrompt;
};

} // namespace sc
