// SPDX-License-Identifier: GPL-3.0-or-later
#include "commands.h"
#include "drawing.h"
#include "imageoutput.h"
#include "inputs.h"

#include "engine/coach.h"

#include <QFileInfo>

namespace sc::cli {

namespace {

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
    const QCommandLineOption theme(
        QStringLiteral("theme"),
        QStringLiteral("board (chalk on slate, the PNG default) or print (white board, dark lines, "
                       "little toner; the playbook's default)."),
        QStringLiteral("NAME"));
    const QCommandLineOption animate(
        QStringLiteral("animate"),
        QStringLiteral("Play the plan instead (one second a step) as DIR/frame-0000.png, ..."),
        QStringLiteral("DIR"));
    const QCommandLineOption fps(QStringLiteral("fps"),
                                 QStringLiteral("With --animate: frames a second (default 25)."),
                                 QStringLiteral("N"));
    parser.addOptions({plan, step, situation, output, size, playbook, theme, animate, fps});
    parser.addPositionalArgument(QStringLiteral("PLANBASE"), QStringLiteral("The planbase."));
    if (const int code = parseArguments(parser, self, args, io, 1, 1); code >= 0)
        return code;
    const QString planbasePath = parser.positionalArguments().constFirst();

    // Usage first, so that a typo never costs a render.
    if (parser.isSet(playbook)) {
        for (const QCommandLineOption *o :
             {&plan, &step, &situation, &output, &size, &animate, &fps})
            if (parser.isSet(*o))
                return usageError(
                    self, QStringLiteral("--playbook takes no --%1").arg(o->names()[0]), io);
    } else if (parser.isSet(animate)) {
        if (!parser.isSet(plan))
            return usageError(self, QStringLiteral("--plan NAME is required"), io);
        for (const QCommandLineOption *o : {&step, &output})
            if (parser.isSet(*o))
                return usageError(self,
                                  QStringLiteral("--animate takes no --%1").arg(o->names()[0]), io);
    } else {
        if (parser.isSet(fps))
            return usageError(self, QStringLiteral("--fps needs --animate DIR"), io);
        if (!parser.isSet(plan))
            return usageError(self, QStringLiteral("--plan NAME is required"), io);
        if (!parser.isSet(output))
            return usageError(self, QStringLiteral("--output FILE.png is required"), io);
        if (QFileInfo(parser.value(output)).suffix().compare(u"png", Qt::CaseInsensitive) != 0)
            return usageError(self, QStringLiteral("--output must name a .png file"), io);
    }
    const QString themeName = parser.value(theme);
    if (parser.isSet(theme) && themeName != u"board" && themeName != u"print")
        return usageError(
            self, QStringLiteral("--theme takes board or print, not '%1'").arg(themeName), io);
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
    int framesPerSecond = 25;
    if (parser.isSet(fps)) {
        bool ok = false;
        framesPerSecond = parser.value(fps).toInt(&ok);
        if (!ok || framesPerSecond < 1 || framesPerSecond > 120)
            return usageError(
                self, QStringLiteral("--fps takes 1 to 120, not '%1'").arg(parser.value(fps)), io);
    }
    QSize imageSize = kDefaultImageSize;
    if (parser.isSet(size)) {
        const std::optional<QSize> s = parseImageSize(parser.value(size));
        if (!s)
            return usageError(self, imageSizeError(parser.value(size)), io);
        imageSize = *s;
    }

    const std::optional<Planbase> planbase = loadPlanbase(planbasePath, io);
    if (!planbase)
        return InvalidInput;

    if (parser.isSet(playbook)) {
        return drawing().writePlaybookPdf(*planbase, parser.value(playbook), themeName != u"board",
                                          self.name, io);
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

    const PlanPicture picture{*planbase,
                              planIndex,
                              stepNumber,
                              world ? &*world : nullptr,
                              bound ? &bound->second : nullptr,
                              bound ? bound->first : 0,
                              imageSize,
                              themeName == u"print"};
    if (parser.isSet(animate))
        return drawing().writePlanAnimation(picture, parser.value(animate), framesPerSecond,
                                            self.name, io);
    if (const int code = drawing().writePlanPng(picture, parser.value(output), self.name, io);
        code != Done)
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
    Command c{
        QStringLiteral("render"),
        QStringLiteral("PLANBASE --plan NAME [--step K] [--situation S] --output FILE.png "
                       "[--size WxH] [--theme board|print] | PLANBASE --plan NAME --animate DIR "
                       "[--fps N] [--situation S] [--size WxH] | PLANBASE --playbook FILE.pdf "
                       "[--theme print|board]"),
        QStringLiteral("Draw a plan, or the board at one of its steps, without any display; "
                       "or write a printable playbook."),
        {},
        {}};
    c.run = [c](const QStringList &args, Io &io) { return run(c, args, io); };
    c.program = [](const QStringList &) { return QString::fromLatin1(kRenderProgram); };
    return c;
}

} // namespace sc::cli
