// SPDX-License-Identifier: GPL-3.0-or-later
// coach-render's half of `coach render` and `coach map --output`: the
// field renderer behind the Drawing hooks.
#include "app/coach/render/renderdrawing.h"

#include "engine/io/savefile.h"
#include "ui/render/renderjobs.h"

#include <QBuffer>
#include <QDir>
#include <QImage>

namespace sc::cli {

namespace {

constexpr int kPngQuality = 80;

/// Writes @p image atomically as PNG; on failure says so on stderr as
/// "coach COMMAND: cannot write PATH: WHY" and returns InvalidInput.
int writePng(const QImage &image, const QString &path, const QString &command, Io &io)
{
    // Encoded in memory, then saved atomically: a full disk is reported in
    // words and never leaves half a PNG behind.
    QBuffer buffer;
    buffer.open(QIODevice::WriteOnly);
    // Quality 80 is zlib level 1 in Qt's PNG writer: some 20 ms less per
    // run for files about an eighth larger.
    if (!image.save(&buffer, "PNG", kPngQuality)) {
        io.err << "coach " << command << ": " << path
               << ": error: cannot encode the picture as PNG\n";
        return InvalidInput;
    }
    QString error;
    if (!writeFileAtomically(path, buffer.data(), &error)) {
        io.err << error << '\n';
        return InvalidInput;
    }
    return Done;
}

/// One frame, drawn once: llvmpipe's time goes into compiling the shaders,
/// not into running them. Without LLVM's optimisation passes a first run on
/// a machine (no Mesa shader cache yet) is 0.1-0.17 s shorter, for the same
/// pixels. A GALLIVM_PERF of the user's own wins. Not for the playbook,
/// which draws hundreds of frames.
void preferFastShaderCompile()
{
    if (!qEnvironmentVariableIsSet("GALLIVM_PERF"))
        qputenv("GALLIVM_PERF", "nopt");
}

int writePlanPng(const PlanPicture &p, const QString &path, const QString &command, Io &io)
{
    preferFastShaderCompile();
    QString error;
    const QImage image =
        renderPlanImage(p.planbase, p.plan, p.step, p.situation, p.size, p.binding, p.variant,
                        &error, nullptr, p.print ? Theme::Print : Theme::Board);
    if (image.isNull()) {
        io.err << "coach " << command << ": " << error << '\n';
        return InvalidInput;
    }
    return writePng(image, path, command, io);
}

int writePlanAnimation(const PlanPicture &p, const QString &dir, int fps, const QString &command,
                       Io &io)
{
    if (!QDir().mkpath(dir)) {
        io.err << "coach " << command << ": " << dir << ": error: cannot create the directory\n";
        return InvalidInput;
    }
    QString error;
    int failed = Done;
    const int frames = renderPlanAnimation(
        p.planbase, p.plan, p.situation, p.binding, p.variant, p.size,
        p.print ? Theme::Print : Theme::Board, fps,
        [&](const QImage &image, int i) {
            const QString path =
                QDir(dir).filePath(QStringLiteral("frame-%1.png").arg(i, 4, 10, QChar(u'0')));
            failed = writePng(image, path, command, io);
            return failed == Done;
        },
        &error);
    if (frames < 0) {
        io.err << "coach " << command << ": " << error << '\n';
        return InvalidInput;
    }
    if (failed != Done)
        return failed;
    io.out << dir << ": " << frames << " frames at " << fps << " fps\n";
    return Done;
}

int writeCoachMapPng(const Planbase &planbase, const CoachMap &map, QSize size, const QString &path,
                     const QString &command, Io &io)
{
    preferFastShaderCompile();
    QString error;
    const QImage image = renderCoachMapImage(planbase, map, size, &error);
    if (image.isNull()) {
        io.err << "coach " << command << ": " << error << '\n';
        return InvalidInput;
    }
    return writePng(image, path, command, io);
}

int writePlaybook(const Planbase &planbase, const QString &path, bool print, const QString &command,
                  Io &io)
{
    QString error;
    int pages = 0;
    if (!writePlaybookPdf(planbase, path, &error, print ? Theme::Print : Theme::Board, &pages)) {
        io.err << "coach " << command << ": " << error << '\n';
        return InvalidInput;
    }
    io.out << path << ": " << pages << " pages (" << planbase.plans.size() << " plans)\n";
    return Done;
}

} // namespace

void installFieldRenderer()
{
    installDrawing(Drawing{writePlanPng, writePlanAnimation, writeCoachMapPng, writePlaybook});
}

} // namespace sc::cli
