// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/plan/palette.h"

#include "ui/canvas/fieldcanvas.h"
#include "ui/editor/plan/boardcontroller.h"
#include "ui/editor/plan/planedit.h"
#include "ui/editor/tools/abstracttool.h"
#include "ui/editor/tools/placeroletool.h"
#include "ui/editor/tools/toolmanager.h"

#include <QComboBox>
#include <QDragEnterEvent>
#include <QFormLayout>
#include <QListWidget>
#include <QMimeData>
#include <QVBoxLayout>

namespace sc {

const QString Palette::kMimeType = QStringLiteral("application/x-strategist-tool");

namespace {

// The list starts drags that carry the tool's object name.
class PaletteList : public QListWidget
{
public:
    using QListWidget::QListWidget;

protected:
    QStringList mimeTypes() const override { return {Palette::kMimeType}; }
    QMimeData *mimeData(const QList<QListWidgetItem *> &items) const override
    {
        auto *data = new QMimeData;
        if (!items.isEmpty())
            data->setData(Palette::kMimeType,
                          items.first()->data(Qt::UserRole).toString().toUtf8());
        return data;
    }
};

} // namespace

Palette::Palette(ToolManager *tools, BoardController *board, QWidget *parent)
    : QWidget(parent), mTools(tools), mBoard(board), mRole(new QComboBox), mList(new PaletteList)
{
    setObjectName(QStringLiteral("palette"));
    mList->setObjectName(QStringLiteral("paletteList"));
    mList->setDragEnabled(true);
    mList->setDragDropMode(QAbstractItemView::DragOnly);
    mList->setSelectionMode(QAbstractItemView::SingleSelection);
    mList->setIconSize(QSize(22, 22));
    mList->setSpacing(1);
    // The tools that put something on the board, in the toolbar's order.
    for (const AbstractTool *tool : tools->tools()) {
        if (!tool->inPalette())
            continue;
        auto *item = new QListWidgetItem(
            QStringLiteral("%1  %2").arg(tool->iconText(), tool->name()), mList);
        item->setData(Qt::UserRole, tool->objectName());
        item->setToolTip(tool->toolTip());
    }
    mRole->setObjectName(QStringLiteral("paletteRole"));
    mRole->setToolTip(tr("The role the player tool places"));
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(mList, 1);
    auto *form = new QFormLayout;
    form->addRow(tr("Player role"), mRole);
    layout->addLayout(form);

    connect(mList, &QListWidget::itemClicked, this, [this](QListWidgetItem *item) {
        mTools->activate(mTools->tool(item->data(Qt::UserRole).toString()));
    });
    connect(mRole, &QComboBox::activated, this, [this](int index) {
        mTools->playerTool()->setRole(mRole->itemData(index).toString());
        mTools->activate(mTools->playerTool());
    });
    // Not the actions' toggled(): an action is checked before its tool is
    // the board's, so the palette would show the tool before.
    connect(tools, &ToolManager::toolActivated, this, &Palette::syncWithActiveTool);
    connect(board, &BoardController::pageChanged, this, &Palette::updateRoles);
    connect(board, &BoardController::contentChanged, this, &Palette::updateRoles);
    updateRoles();
}

void Palette::syncWithActiveTool()
{
    AbstractTool *active = mTools->activeTool();
    for (int i = 0; i < mList->count(); ++i)
        if (active && mList->item(i)->data(Qt::UserRole).toString() == active->objectName())
            return mList->setCurrentRow(i);
    mList->clearSelection();
}

void Palette::updateRoles()
{
    const QString chosen = mTools->playerTool()->role();
    mRole->clear();
    mRole->addItem(tr("New role"), QString());
    if (const Plan *plan = mBoard->plan())
        for (const QString &role : planedit::planRoles(*plan))
            mRole->addItem(role, role);
    const int index = mRole->findData(chosen);
    mRole->setCurrentIndex(std::max(0, index));
    if (index < 0)
        mTools->playerTool()->setRole({});
}

void Palette::acceptDropsOn(QWidget *canvas)
{
    mCanvas = canvas;
    canvas->setAcceptDrops(true);
    canvas->installEventFilter(this);
}

bool Palette::eventFilter(QObject *watched, QEvent *event)
{
    if (watched != mCanvas)
        return QWidget::eventFilter(watched, event);
    switch (event->type()) {
    case QEvent::DragEnter:
    case QEvent::DragMove: {
        auto *drag = static_cast<QDragMoveEvent *>(event);
        if (!drag->mimeData()->hasFormat(kMimeType) || !mBoard->plan())
            return false;
        drag->acceptProposedAction();
        return true;
    }
    case QEvent::Drop: {
        auto *drop = static_cast<QDropEvent *>(event);
        AbstractTool *tool = mTools->tool(QString::fromUtf8(drop->mimeData()->data(kMimeType)));
        if (!tool)
            return false;
        auto *canvas = static_cast<FieldCanvas *>(mCanvas);
        CanvasMouseEvent at;
        at.widgetPos = drop->position();
        at.field = canvas->widgetToField(drop->position());
        at.region = canvas->regionAt(drop->position());
        at.button = Qt::LeftButton;
        at.buttons = Qt::LeftButton;
        at.modifiers = drop->modifiers();
        mTools->activate(tool);
        tool->dropAt(at);
        drop->acceptProposedAction();
        return true;
    }
    default:
        return false;
    }
}

} // namespace sc
