// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/shell/boardimagewriter.h"

#include "engine/io/savefile.h"
#include "ui/render/gl/offscreenrenderer.h"
#include "ui/render/paint/vectorpainter.h"

#include <QBuffer>
#include <QFileInfo>
#include <QPainter>
#include <QSvgGenerator>

namespace sc {

namespace {

bool fail(QString *error, const QString &why)
{
    if (error)
        *error = why;
    return false;
}

QString suffixOf(const QString &path)
{
    return QFileInfo(path).suffix().toLower();
}

bool encodePng(const FieldScene &scene, const BoardImageRequest &request, QByteArray *data,
               QString *error)
{
    OffscreenRenderer renderer;
    if (!renderer.isValid())
        return fail(error, renderer.errorString());
    const QImage image = request.view
                             ? renderer.render(scene, viewForImage(*request.view, request.size))
                             : renderer.render(scene, request.size);
    if (image.isNull())
        return fail(error, renderer.errorString());
    QBuffer buffer(data);
    buffer.open(QIODevice::WriteOnly);
    if (!image.save(&buffer, "PNG"))
        return fail(error, QStringLiteral("cannot encode the board as PNG"));
    return true;
}

void encodeSvg(const FieldScene &scene, const BoardImageRequest &request, QByteArray *data)
{
    const QSize size = request.size;
    QBuffer buffer(data);
    buffer.open(QIODevice::WriteOnly);
    QSvgGenerator svg;
    svg.setOutputDevice(&buffer);
    svg.setSize(size);
    svg.setViewBox(QRect(QPoint(0, 0), size));
    // QSvgGenerator writes title and description as they are: escape them,
    // or a plan named "A & B" gives a file no XML reader takes.
    svg.setTitle((scene.title.isEmpty() ? QStringLiteral("Board") : scene.title).toHtmlEscaped());
    svg.setDescription(QStringLiteral("A board of Strategist & Coach").toHtmlEscaped());
    QPainter painter(&svg);
    painter.setRenderHint(QPainter::Antialiasing);
    const QRectF target(QPointF(0, 0), QSizeF(size));
    if (request.view)
        vectorpainter::paint(painter, target, scene, viewForImage(*request.view, size));
    else
        vectorpainter::paint(painter, target, scene, QSizeF(size));
}

} // namespace

ViewTransform viewForImage(const ViewTransform &view, QSize size)
{
    const QSizeF viewport(size);
    return ViewTransform::fit(view.visibleFieldRect(), QRectF(QPointF(0, 0), viewport), viewport);
}

bool isBoardImageFormat(const QString &path)
{
    const QString suffix = suffixOf(path);
    return suffix == u"png" || suffix == u"svg";
}

bool writeBoardImage(FieldScene scene, const BoardImageRequest &request, QString *error)
{
    if (!isBoardImageFormat(request.path))
        return fail(
            error,
            QStringLiteral("%1: error: the name must end in .png or .svg").arg(request.path));
    if (request.size.width() < 16 || request.size.height() < 16)
        return fail(error, QStringLiteral("image size %1x%2 is too small")
                               .arg(request.size.width())
                               .arg(request.size.height()));
    // The pointer is not part of the picture: no hover mark, no rubber band.
    clearHover(scene);
    scene.rubberBand.reset();
    scene.theme = request.theme;
    QByteArray data;
    // Encoded in memory, then saved atomically, as `coach render` does.
    if (suffixOf(request.path) == u"svg")
        encodeSvg(scene, request, &data);
    else if (!encodePng(scene, request, &data, error))
        return false;
    return writeFileAtomically(request.path, data, error);
}

} // namespace sc
