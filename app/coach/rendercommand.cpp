// SPDX-License-Identifier: GPL-3.0-or-later
#include "commands.h"
#include "inputs.h"

#include "engine/coach.h"
#include "engine/savefile.h"
#include "ui/render/renderjobs.h"

#include <QBuffer>
#include <QFileInfo>
#include <QRegularExpression>

namespace sc::cli {

namespace {

constexpr QSize kDefaultSize(1280, 800);
constexpr int kMaxSide = 8192;
constexpr int kPngQuality = 80;

std::optional<QSize> parseSize(const QString &text)
{
    static const QRegularExpression pattern(QStringLiteral("^(\\d{1,5})[xX](\\d{1,5})$"));
    const QRegularExpressionMatch m = pattern.match(text);
    if (!m.hasMatch())
        return std::nullopt;
    const QSize size(m.captured(1).toInt(), m.captured(2).toInt());
    if (size.width() < 64 || size.height() < 64 || size.width() > kMaxSide ||
        size.height() > kMaxSide)
        return std::nullopt;
    return size;
}

/// The first consistent variant of @p plan in @p situation and its binding.
std::optional<std::pair<int, Binding>> firstConsistentVariant(const Planbase &planbase, int plan,
                                                              const Situation &situation)
{
    const Coach coach(planbase);
    const World world = coach.prepare(situation);
    ApplicablePlan a;
    a.plan = plan;
    for (int v = 0; v < int(planbase.plans[std::size_t(plan)].variants.size()); ++v) {
        if (coach.variantConsistent(plan, v, world, a.robotOfRole)) {
            a.variant = v;
            return std::make_pair(v, coach.bindingOf(a, world));
        }
    }
    return std::nullopt;
}

int writePng(const QImage &image, const QString &path, Io &io)
{
    // Encoded in memory, then saved atomically: a full disk is reported in
    // words and never leaves half a PNG behind.
    QBuffer buffer;
    buffer.open(QIODevice::WriteOnly);
    // Quality 80 is zlib level 1 in Qt's PNG writer: some 20 ms less per
    // run for files about an eighth larger.
    if (!image.save(&buffer, "PNG", kPngQuality)) {
        io.err << path << ": error: cannot encode the picture as PNG\n";
        return InvalidInput;
    }
    QString error;
    if (!writeFileAtomically(path, buffer.data(), &error)) {
        io.err << error << '\n';
        return InvalidInput;
    }
    return Done;
}

int run(const Command &self, const QStringList &args, Io &io)
{
    QCommandLineParser parser;
    const QCommandLineOption plan(QStringLiteral("plan"), QStringLiteral("The plan to draw."),
                                  QStringLiteral("NAME"));
    const QCommandLineOption step(QStringLiteral("step"),
                                  QStringLiteral("Draw the board at step K (1-based)."),
                                  QStringLiteral("K"));
    const QCommandLineOption situation(
        QStringLiteral("situation"),
        QStringLiteral("Draw its robots and the binding of the plan's first consistent variant."),
        QStringLiteral("S"));
    const QCommandLineOption output(QStringLiteral("output"), QStringLiteral("The PNG to write."),
                                    QStringLiteral("FILE.png"));
    const QCommandLineOption size(QStringLiteral("size"),
                                  QStringLiteral("Image size in pixels (default 1280x800)."),
                                  QStringLiteral("WxH"));
    const QCommandLineOption playbook(
        QStringLiteral("playbook"),
        QStringLiteral("Write a printable playbook of every plan instead."),
        QStringLiteral("FILE.pdf"));
    parser.addOptions({plan, step, situation, output, size, playbook});
    parser.addPositionalArgument(QStringLiteral("PLANBASE"), QStringLiteral("The planbase."));
    if (const int code = parseArguments(parser, self, args, io, 1, 1); code >= 0)
        return code;
    const QString planbasePath = parser.positionalArguments().constFirst();

    // Usage first, so that a typo never costs a render.
    if (parser.isSet(playbook)) {
        for (const QCommandLineOption *o : {&plan, &step, &situation, &output, &size})
            if (parser.isSet(*o))
                return usageError(
                    self, QStringLiteral("--playbook takes no --%1").arg(o->names()[0]), io);
    } else {
        if (!parser.isSet(plan))
            return usageError(self, QStringLiteral("--plan NAME is required"), io);
        if (!parser.isSet(output))
            return usageError(self, QStringLiteral("--output FILE.png is required"), io);
        if (QFileInfo(parser.value(output)).suffix().compare(u"png", Qt::CaseInsensitive) != 0)
            return usageError(self, QStringLiteral("--output must name a .png file"), io);
    }
    std::optional<int> stepNumber;
    if (parser.isSet(step)) {
        bool ok = false;
        stepNumber = parser.value(step).toInt(&ok);
        if (!ok)
            return usageError(
                self,
                QStringLiteral("--step takes a whole number, not '%1'").arg(parser.value(step)),
                io);
    }
    QSize imageSize = kDefaultSize;
    if (parser.isSet(size)) {
        const std::optional<QSize> s = parseSize(parser.value(size));
        if (!s)
            return usageError(self,
                              QStringLiteral("--size takes WxH, each 64 to %1, not '%2'")
                                  .arg(kMaxSide)
                                  .arg(parser.value(size)),
                              io);
        imageSize = *s;
    }

    const std::optional<Planbase> planbase = loadPlanbase(planbasePath, io);
    if (!planbase)
        return InvalidInput;

    if (parser.isSet(playbook)) {
        QString error;
        if (!writePlaybookPdf(*planbase, parser.value(playbook), &error)) {
            io.err << "coach render: " << error << '\n';
            return InvalidInput;
        }
        io.out << parser.value(playbook) << ": " << planbase->plans.size() << " page(s)\n";
        return Done;
    }

    const int planIndex = planbase->indexOfPlan(parser.value(plan));
    if (planIndex < 0) {
        io.err << "coach render: " << planbasePath << " has no plan named '" << parser.value(plan)
               << "'\n";
        return InvalidInput;
    }
    const int steps = int(planbase->plans[std::size_t(planIndex)].steps.size());
    if (stepNumber && (*stepNumber < 1 || *stepNumber > steps)) {
        io.err << "coach render: step " << *stepNumber << " is out of range: plan '"
               << parser.value(plan) << "' has " << steps << " step(s)\n";
        return InvalidInput;
    }
    std::optional<Situation> world;
    std::optional<std::pair<int, Binding>> bound;
    if (parser.isSet(situation)) {
        world = loadSituation(parser.value(situation), io);
        if (!world)
            return InvalidInput;
        bound = firstConsistentVariant(*planbase, planIndex, *world);
        if (!bound)
            io.err << "coach render: note: no variant of '" << parser.value(plan)
                   << "' is consistent in " << parser.value(situation)
                   << "; drawing its robots without a binding\n";
    }

    // One frame, drawn once: llvmpipe's time goes into compiling the
    // shaders, not into running them. Without LLVM's optimisation passes a
    // first run on a machine (no Mesa shader cache yet) is 0.1-0.17 s
    // shorter, for the same pixels. Not for the playbook, which draws
    // hundreds of frames; a GALLIVM_PERF of the user's own wins.
    if (!qEnvironmentVariableIsSet("GALLIVM_PERF"))
        qputenv("GALLIVM_PERF", "nopt");
    QString error;
    const QImage image =
        renderPlanImage(*planbase, planIndex, stepNumber, world ? &*world : nullptr, imageSize,
                        bound ? &bound->second : nullptr, bound ? bound->first : 0, &error);
    if (image.isNull()) {
        io.err << "coach render: " << error << '\n';
        return InvalidInput;
    }
    if (const int code = writePng(image, parser.value(output), io); code != Done)
        return code;
    io.out << parser.value(output) << ": " << parser.value(plan);
    if (stepNumber)
        io.out << ", step " << *stepNumber << " of " << steps;
    if (bound)
        io.out << ", variant " << bound->first + 1 << ' ' << bindingText(bound->second);
    io.out << ", " << imageSize.width() << 'x' << imageSize.height() << '\n';
    return Done;
}

} // namespace

Command renderCommand()
{
    Command c{QStringLiteral("render"),
              QStringLiteral("PLANBASE --plan NAME [--step K] [--situation S] --output FILE.png "
                             "[--size WxH] | PLANBASE --playbook FILE.pdf"),
              QStringLiteral("Draw a plan, or the board at one of its steps, without any display; "
                             "or write a printable playbook."),
              {}};
    c.run = [c](const QStringList &args, Io &io) { return run(c, args, io); };
    return c;
}

} // namespace sc::cli
