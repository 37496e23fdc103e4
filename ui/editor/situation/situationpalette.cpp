// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/situation/situationpalette.h"

#include "ui/canvas/fieldcanvas.h"
#include "ui/editor/documents/situationcommands.h"
#include "ui/editor/situation/situationcontroller.h"
#include "ui/editor/tools/situationtool.h"

#include <QComboBox>
#include <QDragEnterEvent>
#include <QFormLayout>
#include <QLabel>
#include <QListWidget>
#include <QMimeData>
#include <QVBoxLayout>

namespace sc {

const QString SituationPalette::kMimeType = QStringLiteral("application/x-strategist-situation");

namespace {

using Placing = SituationTool::Placing;

// The list starts drags that carry the item's placing as a number.
class SituationList : public QListWidget
{
public:
    using QListWidget::QListWidget;

protected:
    QStringList mimeTypes() const override { return {SituationPalette::kMimeType}; }
    QMimeData *mimeData(const QList<QListWidgetItem *> &items) const override
    {
        auto *data = new QMimeData;
        if (!items.isEmpty())
            data->setData(SituationPalette::kMimeType,
                          QByteArray::number(items.first()->data(Qt::UserRole).toInt()));
        return data;
    }
};

struct Item
{
    Placing placing;
    const char *symbol;
    const char *text;
    const char *tip;
};

const Item kItems[] = {
    {Placing::Nothing, "\u2196", QT_TRANSLATE_NOOP("sc::SituationPalette", "Move robots and ball"),
     QT_TRANSLATE_NOOP("sc::SituationPalette", "Drag robots and the ball on the field")},
    {Placing::OwnRobot, "\u25cf", QT_TRANSLATE_NOOP("sc::SituationPalette", "Own robot"),
     QT_TRANSLATE_NOOP("sc::SituationPalette",
                       "Click the field (or drop here) to add an own robot")},
    {Placing::Opponent, "\u25cf", QT_TRANSLATE_NOOP("sc::SituationPalette", "Opponent robot"),
     QT_TRANSLATE_NOOP("sc::SituationPalette",
                       "Click the field (or drop here) to add an opponent")},
    {Placing::Ball, "\u25cb", QT_TRANSLATE_NOOP("sc::SituationPalette", "Ball"),
     QT_TRANSLATE_NOOP("sc::SituationPalette", "Click the field to put the ball there")},
};

} // namespace

SituationPalette::SituationPalette(SituationController *controller, QWidget *parent)
    : QWidget(parent), mController(controller), mList(new SituationList), mGameState(new QComboBox)
{
    setObjectName(QStringLiteral("situationPalette"));
    mList->setObjectName(QStringLiteral("situationPaletteList"));
    mList->setDragEnabled(true);
    mList->setDragDropMode(QAbstractItemView::DragOnly);
    mList->setSelectionMode(QAbstractItemView::SingleSelection);
    mList->setSpacing(1);
    for (const Item &item : kItems) {
        auto *row = new QListWidgetItem(
            QStringLiteral("%1  %2").arg(QString::fromUtf8(item.symbol), tr(item.text)), mList);
        row->setData(Qt::UserRole, int(item.placing));
        row->setToolTip(tr(item.tip));
        if (item.placing == Placing::Opponent)
            row->setForeground(QColor(0xe0, 0x5a, 0x4f));
        else if (item.placing == Placing::OwnRobot)
            row->setForeground(QColor(0x3f, 0x7f, 0xc0));
    }
    auto *hint = new QLabel(tr("Double-click a robot to make it the ball carrier; Delete removes "
                               "the robot under the pointer."));
    hint->setWordWrap(true);
    mGameState->setObjectName(QStringLiteral("situationGameState"));
    mGameState->setToolTip(tr("Running play, or the set piece the referee has given: plans "
                              "without a game state apply in running play only"));
    for (int i = 0; i < kGameStateCount; ++i)
        mGameState->addItem(gameStateName(GameState(i)), i);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(mList, 1);
    auto *form = new QFormLayout;
    form->addRow(tr("Game state"), mGameState);
    layout->addLayout(form);
    layout->addWidget(hint);

    connect(mGameState, &QComboBox::activated, this, [this](int index) {
        const auto state = GameState(mGameState->itemData(index).toInt());
        SituationDocument *document = mController->document();
        if (document && document->situation().gameState != state)
            mController->push(new SetGameState(document, state));
    });
    connect(controller, &SituationController::documentChanged, this,
            &SituationPalette::syncGameState);
    connect(controller, &SituationController::situationChanged, this,
            &SituationPalette::syncGameState);
    syncGameState();

    connect(mList, &QListWidget::itemClicked, this, [this](QListWidgetItem *item) {
        mController->tool()->setPlacing(Placing(item->data(Qt::UserRole).toInt()));
        // The next click is on the field; so are Delete and Esc.
        mController->canvas()->setFocus();
    });
    connect(controller->tool(), &SituationTool::placingChanged, this,
            &SituationPalette::syncWithTool);
    syncWithTool();
}

void SituationPalette::syncWithTool()
{
    const int placing = int(mController->tool()->placing());
    for (int i = 0; i < mList->count(); ++i)
        if (mList->item(i)->data(Qt::UserRole).toInt() == placing)
            return mList->setCurrentRow(i);
}

void SituationPalette::syncGameState()
{
    const SituationDocument *document = mController->document();
    mGameState->setEnabled(document != nullptr);
    mGameState->setCurrentIndex(document ? int(document->situation().gameState) : 0);
}

void SituationPalette::acceptDropsOn(QWidget *canvas)
{
    mCanvas = canvas;
    canvas->setAcceptDrops(true);
    canvas->installEventFilter(this);
}

bool SituationPalette::eventFilter(QObject *watched, QEvent *event)
{
    if (watched != mCanvas)
        return QWidget::eventFilter(watched, event);
    const bool dragging = event->type() == QEvent::DragEnter || event->type() == QEvent::DragMove;
    if (!dragging && event->type() != QEvent::Drop)
        return false;
    auto *drop = static_cast<QDropEvent *>(event);
    if (!drop->mimeData()->hasFormat(kMimeType) || !mController->isActive() ||
        !mController->document())
        return false;
    if (event->type() == QEvent::Drop) {
        const auto placing = Placing(drop->mimeData()->data(kMimeType).toInt());
        auto *canvas = static_cast<FieldCanvas *>(mCanvas);
        mController->tool()->placeAt(placing, canvas->widgetToField(drop->position()));
    }
    drop->acceptProposedAction();
    return true;
}

} // namespace sc
