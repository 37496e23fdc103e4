// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/coach/memorypanel.h"

#include "engine/io/memoryfilename.h"
#include "engine/selection/beta22.h"
#include "ui/editor/coach/certaintychart.h"
#include "ui/editor/coach/coachsession.h"

#include <QComboBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QSplitter>
#include <QStandardPaths>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>

namespace sc {

namespace {

enum Column
{
    ExpertColumn,
    KeyColumn,
    SuccessColumn,
    FailureColumn,
    ModeColumn,
    IntervalColumn,
    ColumnCount
};

const QString kDirectoryKey = QStringLiteral("coach/memoryDirectory");

QString defaultDirectory()
{
    QString fromEnv = qEnvironmentVariable("SC_MEMORY_DIR");
    if (!fromEnv.isEmpty())
        return fromEnv;
    QString chosen = QSettings().value(kDirectoryKey).toString();
    if (!chosen.isEmpty())
        return chosen;
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
           QStringLiteral("/memories");
}

QTableWidgetItem *cell(const QString &text, bool number = false)
{
    auto *item = new QTableWidgetItem(text);
    item->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
    if (number)
        item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    return item;
}

} // namespace

// Over 60 lines before .clang-tidy set the limit; split it when it next changes.
// NOLINTNEXTLINE(readability-function-size)
MemoryPanel::MemoryPanel(CoachSession *session, QWidget *parent)
    : QWidget(parent), mSession(session), mDirectory(defaultDirectory())
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    auto *row = new QHBoxLayout;
    row->addWidget(new QLabel(tr("Opponent:")));
    mOpponent = new QComboBox;
    mOpponent->setObjectName(QStringLiteral("memoryOpponentBox"));
    mOpponent->setEditable(true);
    mOpponent->setInsertPolicy(QComboBox::NoInsert);
    mOpponent->lineEdit()->setPlaceholderText(tr("the opponent team's name"));
    mOpponent->setToolTip(tr("The memory belongs to this opponent: one file per opponent"));
    connect(mOpponent, &QComboBox::textActivated, this,
            [this](const QString &name) { selectOpponent(name); });
    row->addWidget(mOpponent, 1);
    // Beside the name, not among the buttons: four buttons widen the dock.
    auto *folder = new QToolButton;
    folder->setObjectName(QStringLiteral("memoryFolderButton"));
    folder->setText(tr("Folder\u2026"));
    folder->setToolTip(tr("The folder of the memories, one file per opponent (remembered)"));
    connect(folder, &QToolButton::clicked, this, [this] {
        const QString dir =
            QFileDialog::getExistingDirectory(this, tr("Folder of the memories"), mDirectory);
        if (!dir.isEmpty())
            chooseDirectory(dir);
    });
    row->addWidget(folder);
    layout->addLayout(row);
    auto *buttons = new QHBoxLayout;
    buttons->addStretch(1);
    auto addButton = [&](const QString &text, const QString &name, auto slot) {
        auto *b = new QPushButton(text);
        b->setObjectName(name);
        connect(b, &QPushButton::clicked, this, slot);
        buttons->addWidget(b);
    };
    addButton(tr("Load"), QStringLiteral("loadMemoryButton"),
              [this] { selectOpponent(mOpponent->currentText()); });
    addButton(tr("Save"), QStringLiteral("saveMemoryButton"), [this] {
        QString error;
        if (!save(&error))
            QMessageBox::warning(this, tr("Save memory"), error);
    });
    addButton(tr("Reset"), QStringLiteral("resetMemoryButton"), &MemoryPanel::reset);
    layout->addLayout(buttons);
    mFile = new QLabel;
    mFile->setObjectName(QStringLiteral("memoryFileLabel"));
    mFile->setWordWrap(true);
    mFile->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    mFile->setTextInteractionFlags(Qt::TextSelectableByMouse);
    mFile->hide(); // until a memory is loaded: an empty line would gap the tab
    layout->addWidget(mFile);

    auto *split = new QSplitter(Qt::Vertical);
    mTable = new QTableWidget(0, ColumnCount);
    mTable->setObjectName(QStringLiteral("memoryTable"));
    mTable->setHorizontalHeaderLabels(
        {tr("Expert"), tr("Key"), tr("Success"), tr("Failure"), tr("Mode"), tr("90% interval")});
    mTable->verticalHeader()->hide();
    mTable->verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 6);
    mTable->setSelectionBehavior(QAbstractItemView::SelectRows);
    mTable->setSelectionMode(QAbstractItemView::SingleSelection);
    // The counts are what a coach reads: every column as wide as its
    // contents but the key, which refreshTable() caps (a long plan name is
    // cut, whole in its tooltip), so in the narrow dock the successes and
    // failures show beside the key instead of off to the right.
    mTable->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    mTable->horizontalHeader()->setSectionResizeMode(KeyColumn, QHeaderView::Interactive);
    connect(mTable, &QTableWidget::itemSelectionChanged, this, &MemoryPanel::showSelected);
    split->addWidget(mTable);
    mChart = new CertaintyChart;
    split->addWidget(mChart);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 2);
    layout->addWidget(split, 1);

    connect(mSession, &CoachSession::memoryChanged, this, &MemoryPanel::refreshTable);
    connect(mSession, &CoachSession::learned, this, &MemoryPanel::autosave);
    refreshOpponents();
    refreshTable();
}

void MemoryPanel::setDirectory(const QString &directory)
{
    mDirectory = directory;
    refreshOpponents();
}

void MemoryPanel::chooseDirectory(const QString &directory)
{
    QSettings().setValue(kDirectoryKey, directory);
    setDirectory(directory);
    if (!mSession->opponentName().isEmpty())
        setFileText(tr("Memories now in %1: %2 is saved there on its next outcome")
                        .arg(directory, mSession->opponentName()));
}

QString MemoryPanel::fileFor(const QString &name) const
{
    const QString team = name.trimmed();
    // The opponent list shows file names; one with '~' is a changed name's
    // file (no name maps to itself with a '~'), so it means that file.
    QString listed = QDir(mDirectory).filePath(team + QStringLiteral(".memory.xml"));
    if (team.contains(u'~') && QFileInfo::exists(listed))
        return listed;
    return QDir(mDirectory).filePath(memoryFileNameForTeam(team));
}

void MemoryPanel::refreshOpponents()
{
    const QString current = mOpponent->currentText();
    mOpponent->clear();
    QStringList names;
    for (const QString &f :
         QDir(mDirectory).entryList({QStringLiteral("*.memory.xml")}, QDir::Files))
        names << f.chopped(int(qstrlen(".memory.xml")));
    if (!current.isEmpty() && !names.contains(current))
        names << current;
    names.sort();
    mOpponent->addItems(names);
    mOpponent->setCurrentText(current);
}

bool MemoryPanel::selectOpponent(const QString &name, QString *error)
{
    QString message;
    const QString file = fileFor(name);
    if (!mSession->loadMemory(file, &message)) {
        if (error)
            *error = message;
        else
            QMessageBox::warning(this, tr("Load memory"), message);
        return false;
    }
    mSession->setOpponentName(name);
    mOpponent->setCurrentText(name);
    // Each outcome learnt is saved at once (autosave()): say where.
    setFileText(QFileInfo::exists(file)
                    ? tr("Memory of %1, saved after each outcome: %2").arg(name, file)
                    : tr("New memory for %1, saved after each outcome as %2").arg(name, file));
    return true;
}

bool MemoryPanel::save(QString *error)
{
    const QString name =
        mOpponent->currentText().isEmpty() ? QStringLiteral("default") : mOpponent->currentText();
    const QString file = fileFor(name);
    if (!QDir().mkpath(mDirectory)) {
        if (error)
            *error = tr("%1: cannot create the directory").arg(mDirectory);
        return false;
    }
    if (!mSession->saveMemory(file, error))
        return false;
    mSession->setOpponentName(name);
    setFileText(tr("Memory of %1 saved: %2").arg(name, file));
    refreshOpponents();
    return true;
}

bool MemoryPanel::followOpponent(const QString &name)
{
    const QString team = name.trimmed();
    if (team.isEmpty() || team == mSession->opponentName())
        return true;
    if (!maybeSave())
        return false;
    return selectOpponent(team);
}

void MemoryPanel::autosave()
{
    if (mSession->opponentName().isEmpty())
        return; // no file to name yet: asked about on quit
    QString error;
    if (!save(&error))
        setFileText(tr("Not saved (asked again on quit): %1").arg(error));
}

bool MemoryPanel::maybeSave()
{
    if (!mSession->isMemoryModified())
        return true;
    const QString name = mOpponent->currentText().trimmed();
    const QMessageBox::StandardButton answer = askUnsaved(name);
    if (answer == QMessageBox::Discard)
        return true;
    if (answer != QMessageBox::Save)
        return false;
    QString error;
    if (save(&error))
        return true;
    QMessageBox::warning(this, tr("Save memory"), error);
    return false;
}

QMessageBox::StandardButton MemoryPanel::askUnsaved(const QString &opponent)
{
    if (mPrompt)
        return mPrompt(opponent);
    const QString file = fileFor(opponent.isEmpty() ? QStringLiteral("default") : opponent);
    return QMessageBox::question(
        this, tr("Coach memory"),
        tr("The Coach learnt outcomes that are not saved. Save them to %1?").arg(file),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
}

void MemoryPanel::reset()
{
    mSession->setMemory(CoachMemory{});
    setFileText(tr("Memory reset: nothing learnt yet (not saved)"));
}

void MemoryPanel::setFileText(const QString &text)
{
    mFile->setText(text);
    mFile->setVisible(!text.isEmpty());
}

void MemoryPanel::refreshTable()
{
    const QString selectedKey = mChart->key();
    mTable->setRowCount(0);
    const CoachMemory &memory = mSession->memory();
    const Factors factors = mSession->factors();
    int selectRow = -1;
    for (auto t = memory.tables().cbegin(); t != memory.tables().cend(); ++t) {
        for (auto r = t.value().cbegin(); r != t.value().cend(); ++r) {
            const int row = mTable->rowCount();
            mTable->insertRow(row);
            const Beta22 beta(r.value(), factors);
            const auto [lo, hi] = beta.credibleInterval(0.9);
            mTable->setItem(row, ExpertColumn, cell(t.key()));
            QTableWidgetItem *keyCell = cell(r.key());
            keyCell->setToolTip(r.key());
            mTable->setItem(row, KeyColumn, keyCell);
            mTable->setItem(row, SuccessColumn, cell(Record::countText(r.value().success), true));
            mTable->setItem(row, FailureColumn, cell(Record::countText(r.value().failure), true));
            mTable->setItem(row, ModeColumn, cell(QString::number(beta.mode(), 'f', 3), true));
            mTable->setItem(
                row, IntervalColumn,
                cell(QStringLiteral("%1 \u2013 %2").arg(lo, 0, 'f', 3).arg(hi, 0, 'f', 3)));
            if (t.key() + QLatin1Char('/') + r.key() == selectedKey)
                selectRow = row;
        }
    }
    mTable->resizeColumnToContents(KeyColumn);
    const int widest = fontMetrics().horizontalAdvance(QStringLiteral("pass@38>48 wide"));
    if (mTable->columnWidth(KeyColumn) > widest)
        mTable->setColumnWidth(KeyColumn, widest);
    if (selectRow >= 0)
        mTable->selectRow(selectRow);
    else
        mChart->showRecord({}, {}, factors);
}

void MemoryPanel::showSelected()
{
    const QList<QTableWidgetItem *> items = mTable->selectedItems();
    if (items.isEmpty())
        return;
    const int row = items.front()->row();
    const QString expert = mTable->item(row, ExpertColumn)->text();
    const QString key = mTable->item(row, KeyColumn)->text();
    mChart->showRecord(expert + QLatin1Char('/') + key, mSession->memory().record(expert, key),
                       mSession->factors());
}

} // namespace sc
