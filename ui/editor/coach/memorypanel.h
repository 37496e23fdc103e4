// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QDir>
#include <QWidget>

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
class MemoryPanel : public QWidget
{
    Q_OBJECT
public:
    explicit MemoryPanel(CoachSession *session, QWidget *parent = nullptr);

    /// Where the per-opponent memories live (default: the application data
    /// directory's `memories`; SC_MEMORY_DIR overrides it).
    void setDirectory(const QString &directory);
    QString directory() const { return mDirectory; }
    /// The file of the opponent named @p name (trimmed), or the file the
    /// opponent list shows as @p name.
    QString fileFor(const QString &name) const;

    /// Switches to opponent @p name and loads its memory (missing = empty).
    bool selectOpponent(const QString &name, QString *error = nullptr);
    bool save(QString *error = nullptr);
    void reset();

    QTableWidget *table() const { return mTable; }
    CertaintyChart *chart() const { return mChart; }
    QComboBox *opponentBox() const { return mOpponent; }

private:
    /// The line under the buttons, shown once it has something to say.
    void setFileText(const QString &text);
    void refreshTable();
    void refreshOpponents();
    void showSelected();

    CoachSession *mSession;
    QString mDirectory;
    QComboBox *mOpponent = nullptr;
    QLabel *mFile = nullptr;
    QTableWidget *mTable = nullptr;
    CertaintyChart *mChart = nullptr;
};

} // namespace sc
