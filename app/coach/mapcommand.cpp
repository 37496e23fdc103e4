// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/coach/commands.h"
#include "app/coach/inputs.h"
#include "app/coach/render/drawing.h"
#include "app/coach/render/imageoutput.h"
#include "app/coach/sessionoptions.h"

#include "engine/selection/coachmap.h"

#include <QFileInfo>
#include <QJsonArray>

#include <map>

namespace sc::cli {

namespace {

/// As docs/formats.md, "What would the Coach pick here" has it: 80 regions in order, each with its
/// applicable plans.
QJsonObject mapJson(const Coach &coach, const CoachMap &map)
{
    const auto &plans = coach.planbase().plans;
    QJsonArray regions;
    for (const CoachMapCell &cell : map.cells) {
        QJsonArray assessed;
        for (const PlanAssessment &a : cell.plans)
            assessed.append(QJsonObject{{QStringLiteral("plan"), plans[a.applicable.plan].name},
                                        {QStringLiteral("probability"), a.probability}});
        regions.append(
            QJsonObject{{QStringLiteral("region"), cell.region},
                        {QStringLiteral("applicable"), int(cell.plans.size())},
                        {QStringLiteral("top"), cell.top >= 0 ? QJsonValue(plans[cell.top].name)
                                                              : QJsonValue(QJsonValue::Null)},
                        {QStringLiteral("probability"), cell.probability},
                        {QStringLiteral("plans"), assessed}});
    }
    return {{QStringLiteral("ballcarrier"), map.ballCarrierId},
            {QStringLiteral("regions"), regions}};
}

/// The field as 8 rows of 10 cells, each the top plan's number and its
/// probability, and the numbers' plans below: what fits a terminal.
void printMap(const Coach &coach, const CoachMap &map, Io &io)
{
    io.out << "ball carrier: robot " << map.ballCarrierId
           << ", moved with the ball to each region; own goal on the left, attacking right\n"
           << "each cell: the number of the likeliest plan (listed below) and its probability;\n"
           << "row r, column c is region 10*(r-1) + c\n\n";
    io.out << "regions ";
    for (int col = 1; col <= kColumns; ++col)
        io.out << QString::number(col).rightJustified(8);
    io.out << '\n';
    std::map<int, int> regionsOfPlan;
    for (int row = 0; row < kRows; ++row) {
        io.out << QStringLiteral("%1-%2")
                      .arg(row * kColumns + 1)
                      .arg(row * kColumns + kColumns)
                      .rightJustified(6)
               << "  ";
        for (int col = 0; col < kColumns; ++col) {
            const CoachMapCell &cell = map.cells[std::size_t(row) * kColumns + std::size_t(col)];
            QString text = QStringLiteral("-");
            if (cell.top >= 0) {
                ++regionsOfPlan[cell.top];
                text = QStringLiteral("%1 %2")
                           .arg(cell.top + 1)
                           .arg(QString::number(cell.probability, 'f', 2));
            }
            io.out << text.rightJustified(8);
        }
        io.out << '\n';
    }
    io.out << '\n';
    if (regionsOfPlan.empty())
        io.out << "no plan is applicable in any region\n";
    for (const auto &[plan, regions] : regionsOfPlan)
        io.out << QString::number(plan + 1).rightJustified(4) << "  "
               << coach.planbase().plans[plan].name << " (top in " << regions << " region"
               << (regions == 1 ? "" : "s") << ")\n";
}

/// --output and --size: the heatmap to draw, if any.
struct Heatmap
{
    QString path; ///< empty: none
    QSize size = kDefaultImageSize;
};

/// Reads --output and --size into @p heatmap; an error message, or empty.
QString readHeatmap(const QCommandLineParser &parser, const QCommandLineOption &output,
                    const QCommandLineOption &size, Heatmap &heatmap)
{
    if (parser.isSet(output) &&
        QFileInfo(parser.value(output)).suffix().compare(u"png", Qt::CaseInsensitive) != 0)
        return QStringLiteral("--output must name a .png file");
    if (parser.isSet(size) && !parser.isSet(output))
        return QStringLiteral("--size needs --output");
    if (parser.isSet(size)) {
        const std::optional<QSize> s = parseImageSize(parser.value(size));
        if (!s)
            return imageSizeError(parser.value(size));
        heatmap.size = *s;
    }
    heatmap.path = parser.value(output);
    return {};
}

void printText(const Session &session, const CoachMap &map, const Heatmap &heatmap, Io &io)
{
    if (const QString how = session.selectionText(); !how.isEmpty())
        io.out << how << '\n';
    printMap(*session.coach, map, io);
    if (!heatmap.path.isEmpty())
        io.out << "\n"
               << heatmap.path << ": " << heatmap.size.width() << 'x' << heatmap.size.height()
               << '\n';
}

int run(const Command &self, const QStringList &args, Io &io)
{
    QCommandLineParser parser;
    SessionOptions options(QStringLiteral("Print the map as JSON."));
    const QCommandLineOption output(QStringLiteral("output"),
                                    QStringLiteral("Also draw the map as a heatmap PNG."),
                                    QStringLiteral("FILE.png"));
    const QCommandLineOption size(QStringLiteral("size"),
                                  QStringLiteral("Image size in pixels (default 1280x800)."),
                                  QStringLiteral("WxH"));
    parser.addOptions({options.json, output, size});
    options.addMemoryOptions(parser, SessionOptions::Coaching::Adaptive);
    if (const int code = options.parse(parser, self, args, io); code >= 0)
        return code;
    Heatmap heatmap;
    if (const QString error = readHeatmap(parser, output, size, heatmap); !error.isEmpty())
        return usageError(self, error, io);
    const auto session = options.open(parser, io);
    if (!session)
        return InvalidInput;
    const Coach &coach = *session->coach;
    QString error;
    const std::optional<CoachMap> map = computeCoachMap(coach, session->situation, &error);
    if (!map) {
        io.err << "coach map: " << parser.positionalArguments()[1] << ": " << error << '\n';
        return InvalidInput;
    }
    if (!heatmap.path.isEmpty()) {
        if (const int code = drawing().writeCoachMapPng(coach.planbase(), *map, heatmap.size,
                                                        heatmap.path, self.name, io);
            code != Done)
            return code;
    }
    if (options.isJson(parser)) {
        QJsonObject result = mapJson(coach, *map);
        session->addSelectionJson(result);
        printJson(result, io);
    } else {
        printText(*session, *map, heatmap, io);
    }
    return Done;
}

/// True when the command line draws (--output): then it runs in coach-render.
bool draws(const QStringList &args)
{
    // As QCommandLineParser reads options: "--output", "-output", "--output=F".
    for (const QString &arg : args) {
        if (arg == u"--")
            return false;
        if (arg.startsWith(u"--output") || arg.startsWith(u"-output"))
            return true;
    }
    return false;
}

} // namespace

Command mapCommand()
{
    Command c = makeCommand(
        QStringLiteral("map"),
        QStringLiteral(
            "PLANBASE SITUATION [--memory M] [--success-factor F] "
            "[--failure-factor F] [--selection proportional|thompson|greedy-mode] "
            "[--context] [--discount G] [--detect-change] [--sharpen N] [--samples N] [--adaptive] "
            "[--json] [--output FILE.png] [--size WxH]"),
        QStringLiteral("Show, region by region, which plan the Coach would most likely "
                       "pick with the ball there."),
        run);
    c.program = [](const QStringList &args) {
        return draws(args) ? QString::fromLatin1(kRenderProgram) : QString();
    };
    return c;
}

} // namespace sc::cli
