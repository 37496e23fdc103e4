// SPDX-License-Identifier: GPL-3.0-or-later
#include "imageoutput.h"

#include "engine/savefile.h"

#include <QBuffer>
#include <QRegularExpression>

namespace sc::cli {

namespace {
constexpr int kPngQuality = 80;
}

std::optional<QSize> parseImageSize(const QString &text)
{
    static const QRegularExpression pattern(QStringLiteral("^(\\d{1,5})[xX](\\d{1,5})$"));
    const QRegularExpressionMatch m = pattern.match(text);
    if (!m.hasMatch())
        return std::nullopt;
    const QSize size(m.captured(1).toInt(), m.captured(2).toInt());
    if (size.width() < 64 || size.height() < 64 || size.width() > kMaxImageSide ||
        size.height() > kMaxImageSide)
        return std::nullopt;
    return size;
}

QString imageSizeError(const QString &text)
{
    return QStringLiteral("--size takes WxH, each 64 to %1, not '%2'").arg(kMaxImageSide).arg(text);
}

int writePng(const QImage &image, const QString &path, const QString &command, Io &io)
{
    // Encoded in memory, then saved atomically: a full disk is reported in
    // words and never leaves half a PNG behind.
    QBuffer buffer;
    buffer.open(QIODevice::WriteOnly);
    // Quality 80 is zlib level 1 in Qt's PNG writer: some 20 ms less per
    // run for files about an eighth larger.
    if (!image.save(&buffer, "PNG", kPngQuality)) {
        io.err << "coach " << command << ": " << path << ": error: cannot encode the picture as PNG\n";
        return InvalidInput;
    }
    QString error;
    if (!writeFileAtomically(path, buffer.data(), &error)) {
        io.err << error << '\n';
        return InvalidInput;
    }
    return Done;
}

void preferFastShaderCompile()
{
    // One frame, drawn once: llvmpipe's time goes into compiling the
    // shaders, not into running them. Without LLVM's optimisation passes a
    // first run on a machine (no Mesa shader cache yet) is 0.1-0.17 s
    // shorter, for the same pixels. A GALLIVM_PERF of the user's own wins.
    if (!qEnvironmentVariableIsSet("GALLIVM_PERF"))
        qputenv("GALLIVM_PERF", "nopt");
}

} // namespace sc::cli
