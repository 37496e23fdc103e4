// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/coach/commands.h"
#include "app/coach/inputs.h"
#include "app/coach/render/drawing.h"
#include "app/coach/render/imageoutput.h"

#include "engine/selection/coach.h"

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

/// The options of `coach render`, in --help order.
struct RenderOptions
{
    QCommandLineOption plan{QStringLiteral("plan"), QStringLiteral("The plan to draw."),
                            QStringLiteral("NAME")};
    QCommandLineOption step{QStringLiteral("step"),
                            QStringLiteral("Draw the board at step K (1-based)."),
                            QStringLiteral("K")};
    QCommandLineOption situation{
        QStringLiteral("situation"),
        QStringLiteral("Draw its robots and the binding of the plan's first consistent variant."),
        QStringLiteral("S")};
    QCommandLineOption output{QStringLiteral("output"), QStringLiteral("The PNG to write."),
                              QStringLiteral("FILE.png")};
    QCommandLineOption size{QStringLiteral("size"),
                            QStringLiteral("Image size in pixels (default 1280x800)."),
                            QStringLiteral("WxH")};
    QCommandLineOption playbook{QStringLiteral("playbook"),
                                QStringLiteral("Write a printable playbook of every plan instead."),
                                QStringLiteral("FILE.pdf")};
    QCommandLineOption theme{
        QStringLiteral("theme"),
        QStringLiteral("board (chalk on slate, the PNG default) or print (white board, dark lines, "
                       "little toner; the playbook's default)."),
        QStringLiteral("NAME")};
    QCommandLineOption animate{
        QStringLiteral("animate"),
        QStringLiteral("Play the plan instead (one second a step) as DIR/frame-0000.png, ..."),
        QStringLiteral("DIR")};
    QCommandLineOption fps{QStringLiteral("fps"),
                           QStringLiteral("With --animate: frames a second (default 25)."),
                           QStringLiteral("N")};

    void addTo(QCommandLineParser &parser) const
    {
        parser.addOptions({plan, step, situation, output, size, playbook, theme, animate, fps});
        parser.addPositionalArgument(QStringLiteral("PLANBASE"), QStringLiteral("The planbase."));
    }
};

/// The command line, checked.
struct RenderArgs
{
    QString planbase;
    QString plan;
    std::optional<QString> situation;
    QString output;
    std::optional<QString> playbook; ///< write the playbook, nothing else
    std::optional<QString> animate;  ///< write the frames instead of one PNG
    QString theme;
    std::optional<int> step;
    int fps = 25;
    QSize size = kDefaultImageSize;
};

/// Which options go together, checked before any file is read so that a
/// typo never costs a render; an error message, or empty.
QString checkCombination(const QCommandLineParser &parser, const RenderOptions &o)
{
    if (parser.isSet(o.playbook)) {
        for (const QCommandLineOption *other :
             {&o.plan, &o.step, &o.situation, &o.output, &o.size, &o.animate, &o.fps})
            if (parser.isSet(*other))
                return QStringLiteral("--playbook takes no --%1").arg(other->names()[0]);
    } else if (parser.isSet(o.animate)) {
        if (!parser.isSet(o.plan))
            return QStringLiteral("--plan NAME is required");
        for (const QCommandLineOption *other : {&o.step, &o.output})
            if (parser.isSet(*other))
                return QStringLiteral("--animate takes no --%1").arg(other->names()[0]);
    } else {
        if (parser.isSet(o.fps))
            return QStringLiteral("--fps needs --animate DIR");
        if (!parser.isSet(o.plan))
            return QStringLiteral("--plan NAME is required");
        if (!parser.isSet(o.output))
            return QStringLiteral("--output FILE.png is required");
        if (QFileInfo(parser.value(o.output)).suffix().compare(u"png", Qt::CaseInsensitive) != 0)
            return QStringLiteral("--output must name a .png file");
    }
    return {};
}

/// Reads --theme, --step, --fps and --size into @p a; an error message, or empty.
QString readValues(const QCommandLineParser &parser, const RenderOptions &o, RenderArgs &a)
{
    a.theme = parser.value(o.theme);
    if (parser.isSet(o.theme) && a.theme != u"board" && a.theme != u"print")
        return QStringLiteral("--theme takes board or print, not '%1'").arg(a.theme);
    if (parser.isSet(o.step)) {
        bool ok = false;
        a.step = parser.value(o.step).toInt(&ok);
        if (!ok)
            return QStringLiteral("--step takes a whole number, not '%1'")
                .arg(parser.value(o.step));
    }
    if (parser.isSet(o.fps)) {
        bool ok = false;
        a.fps = parser.value(o.fps).toInt(&ok);
        if (!ok || a.fps < 1 || a.fps > 120)
            return QStringLiteral("--fps takes 1 to 120, not '%1'").arg(parser.value(o.fps));
    }
    if (parser.isSet(o.size)) {
        const std::optional<QSize> s = parseImageSize(parser.value(o.size));
        if (!s)
            return imageSizeError(parser.value(o.size));
        a.size = *s;
    }
    return {};
}

/// Reads the command line into @p a; an error message, or empty.
QString readArgs(const QCommandLineParser &parser, const RenderOptions &o, RenderArgs &a)
{
    if (QString error = checkCombination(parser, o); !error.isEmpty())
        return error;
    if (QString error = readValues(parser, o, a); !error.isEmpty())
        return error;
    a.planbase = parser.positionalArguments().constFirst();
    a.plan = parser.value(o.plan);
    a.output = parser.value(o.output);
    // Given, even empty, is what counts: an empty name is the reader's to refuse.
    const std::pair<const QCommandLineOption *, std::optional<QString> *> paths[] = {
        {&o.situation, &a.situation}, {&o.playbook, &a.playbook}, {&o.animate, &a.animate}};
    for (const auto &[option, into] : paths)
        if (parser.isSet(*option))
            *into = parser.value(*option);
    return {};
}

/// The plan's index, after checking it exists and has the step asked
/// for; -1 after saying why.
int findPlan(const Planbase &planbase, const RenderArgs &a, Io &io)
{
    const int planIndex = planbase.indexOfPlan(a.plan);
    if (planIndex < 0) {
        // Input errors about a file name it (docs/cli.md, "Exit status"); the
        // planbase keeps no plan positions, hence 1:1.
        io.err << a.planbase << ":1:1: error: no plan named '" << a.plan << "'\n";
        return -1;
    }
    const int steps = int(planbase.plans[std::size_t(planIndex)].steps.size());
    if (a.step && (*a.step < 1 || *a.step > steps)) {
        io.err << a.planbase << ":1:1: error: step " << *a.step << " is out of range: plan '"
               << a.plan << "' has " << steps << " step(s)\n";
        return -1;
    }
    return planIndex;
}

/// --situation, loaded, and the binding of the plan's first consistent variant in it.
struct Placed
{
    std::optional<Situation> situation;
    std::optional<std::pair<int, Binding>> bound;
};

/// Loads --situation, if given; false after printing the diagnostics.
bool place(const Planbase &planbase, int planIndex, const RenderArgs &a, Placed &placed, Io &io)
{
    if (!a.situation)
        return true;
    placed.situation = loadSituation(*a.situation, io);
    if (!placed.situation)
        return false;
    placed.bound = firstConsistentVariant(planbase, planIndex, *placed.situation);
    if (!placed.bound)
        io.err << "coach render: note: no variant of '" << a.plan << "' is consistent in "
               << *a.situation << "; drawing its robots without a binding\n";
    return true;
}

/// Draws the plan as --animate frames or the --output PNG (then says what it drew).
int drawPlan(const Planbase &planbase, int planIndex, const RenderArgs &a, const Placed &placed,
             const QString &command, Io &io)
{
    const auto &bound = placed.bound;
    const PlanPicture picture{planbase,
                              planIndex,
                              a.step,
                              placed.situation ? &*placed.situation : nullptr,
                              bound ? &bound->second : nullptr,
                              bound ? bound->first : 0,
                              a.size,
                              a.theme == u"print"};
    if (a.animate)
        return drawing().writePlanAnimation(picture, *a.animate, a.fps, command, io);
    if (const int code = drawing().writePlanPng(picture, a.output, command, io); code != Done)
        return code;
    io.out << a.output << ": " << a.plan;
    if (a.step)
        io.out << ", step " << *a.step << " of "
               << planbase.plans[std::size_t(planIndex)].steps.size();
    if (bound)
        io.out << ", variant " << bound->first + 1 << ' ' << bindingText(bound->second);
    io.out << ", " << a.size.width() << 'x' << a.size.height() << '\n';
    return Done;
}

int run(const Command &self, const QStringList &args, Io &io)
{
    QCommandLineParser parser;
    const RenderOptions o;
    o.addTo(parser);
    if (const int code = parseArguments(parser, self, args, io, 1, 1); code >= 0)
        return code;
    RenderArgs a;
    if (const QString error = readArgs(parser, o, a); !error.isEmpty())
        return usageError(self, error, io);

    const std::optional<Planbase> planbase = loadPlanbase(a.planbase, io);
    if (!planbase)
        return InvalidInput;
    if (a.playbook)
        return drawing().writePlaybookPdf(*planbase, *a.playbook, a.theme != u"board", self.name,
                                          io);
    const int planIndex = findPlan(*planbase, a, io);
    Placed placed;
    if (planIndex < 0 || !place(*planbase, planIndex, a, placed, io))
        return InvalidInput;
    return drawPlan(*planbase, planIndex, a, placed, self.name, io);
}

} // namespace

Command renderCommand()
{
    Command c = makeCommand(
        QStringLiteral("render"),
        QStringLiteral("PLANBASE --plan NAME [--step K] [--situation S] --output FILE.png "
                       "[--size WxH] [--theme board|print] | PLANBASE --plan NAME --animate DIR "
                       "[--fps N] [--situation S] [--size WxH] | PLANBASE --playbook FILE.pdf "
                       "[--theme print|board]"),
        QStringLiteral("Draw a plan, or the board at one of its steps, without any display; "
                       "or write a printable playbook."),
        run);
    c.program = [](const QStringList &) { return QString::fromLatin1(kRenderProgram); };
    return c;
}

} // namespace sc::cli
