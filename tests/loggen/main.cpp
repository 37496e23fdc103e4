// SPDX-License-Identifier: GPL-3.0-or-later
// sc-loggen: writes a synthetic SSL log file (a scripted game, or one of the
// scenarios of scenario.h) for tests and benchmarks of `coach replay`.
#include "scenario.h"
#include "syntheticgame.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QTextStream>

#include <cmath>

namespace {

const char kUsage[] =
    "usage: sc-loggen OUT [--seconds S] [--cameras N] [--index]\n"
    "       sc-loggen --scenario NAME OUT [--seconds S] [--cameras 1|2|4] [--rate HZ]\n"
    "                 [--seed N] [--noise] [--jitter MM] [--drop P] [--ball-missing P]\n"
    "                 [--disagree MM]\n";

struct Options
{
    QCommandLineOption seconds{QStringLiteral("seconds"),
                               QStringLiteral("Length (default 13, a scenario its own)."),
                               QStringLiteral("S")};
    QCommandLineOption cameras{QStringLiteral("cameras"),
                               QStringLiteral("Cameras, 1 to 8 (default 2; scenarios 1, 2 or 4)."),
                               QStringLiteral("N"), QStringLiteral("2")};
    QCommandLineOption index{
        QStringLiteral("index"),
        QStringLiteral("Append an index (uncompressed files, the game only).")};
    QCommandLineOption scenario{QStringLiteral("scenario"),
                                QStringLiteral("Write a scenario: %1.")
                                    .arg(sc::loggen::scenarioNames().join(QStringLiteral(", "))),
                                QStringLiteral("NAME")};
    QCommandLineOption rate{QStringLiteral("rate"),
                            QStringLiteral("Vision frames per second (default 60)."),
                            QStringLiteral("HZ"), QStringLiteral("60")};
    QCommandLineOption seed{QStringLiteral("seed"),
                            QStringLiteral("Seed of the noise (default 1)."), QStringLiteral("N"),
                            QStringLiteral("1")};
    QCommandLineOption noise{QStringLiteral("noise"),
                             QStringLiteral("Jitter 10 mm, drop 0.05, ball missing 0.02, "
                                            "disagreement 30 mm (the flags below override).")};
    QCommandLineOption jitter{QStringLiteral("jitter"),
                              QStringLiteral("Uniform jitter of every seen x and y, mm."),
                              QStringLiteral("MM")};
    QCommandLineOption drop{QStringLiteral("drop"),
                            QStringLiteral("Probability a robot detection is missed."),
                            QStringLiteral("P")};
    QCommandLineOption ballMissing{
        QStringLiteral("ball-missing"),
        QStringLiteral("Probability no camera sees the ball in a frame."), QStringLiteral("P")};
    QCommandLineOption disagree{QStringLiteral("disagree"),
                                QStringLiteral("Overlapping cameras disagree by MM along x."),
                                QStringLiteral("MM")};
};

/// @p value of @p option when set (else @p fallback) into @p out; false when it is no number in
/// [@p lo, @p hi].
bool number(const QCommandLineParser &parser, const QCommandLineOption &option, double fallback,
            double lo, double hi, double &out)
{
    bool ok = true;
    out = parser.isSet(option) ? parser.value(option).toDouble(&ok) : fallback;
    return ok && out >= lo && out <= hi;
}

bool scenarioOptions(const QCommandLineParser &parser, const Options &o,
                     sc::loggen::ScenarioOptions &out)
{
    const bool preset = parser.isSet(o.noise);
    double cameras = 0;
    double seed = 0;
    sc::loggen::VisionNoise &n = out.noise;
    bool ok = number(parser, o.seconds, 0, 0, 36000, out.seconds) &&
              number(parser, o.rate, 60, 1, 1000, out.rate) &&
              number(parser, o.cameras, 2, 1, 4, cameras) &&
              number(parser, o.seed, 1, 0, 9e15, seed) &&
              number(parser, o.jitter, preset ? 10 : 0, 0, 1000, n.jitter) &&
              number(parser, o.drop, preset ? 0.05 : 0, 0, 1, n.drop) &&
              number(parser, o.ballMissing, preset ? 0.02 : 0, 0, 1, n.ballMissing) &&
              number(parser, o.disagree, preset ? 30 : 0, 0, 1000, n.disagree);
    out.cameras = int(cameras);
    out.seed = std::uint64_t(seed);
    return ok && cameras == out.cameras && out.cameras != 3 && seed == double(out.seed);
}

int writeGame(const QCommandLineParser &parser, const Options &o, const QString &out)
{
    sc::loggen::GameOptions g;
    double cameras = 0;
    if (!number(parser, o.seconds, 13, 1e-9, 36000, g.seconds) ||
        !number(parser, o.cameras, 2, 1, 8, cameras) || cameras != std::floor(cameras) ||
        !number(parser, o.rate, 60, 1, 1000, g.rate)) {
        QTextStream(stderr) << kUsage;
        return 2;
    }
    g.cameras = int(cameras);
    g.index = parser.isSet(o.index);
    QString error;
    if (!sc::loggen::writeSyntheticGame(out, g, &error)) {
        QTextStream(stderr) << "sc-loggen: " << error << '\n';
        return 1;
    }
    return 0;
}

} // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Writes a scripted SSL game, or a scenario, as "
                                                    "an SSL_LOG_FILE (gzip when OUT ends in gz)."));
    parser.addHelpOption();
    const Options o;
    parser.addOptions({o.seconds, o.cameras, o.index, o.scenario, o.rate, o.seed, o.noise, o.jitter,
                       o.drop, o.ballMissing, o.disagree});
    parser.addPositionalArgument(QStringLiteral("OUT"), QStringLiteral("The log file to write."));
    parser.process(app);
    QTextStream err(stderr);
    if (parser.positionalArguments().size() != 1) {
        err << kUsage;
        return 2;
    }
    const QString out = parser.positionalArguments().at(0);
    if (!parser.isSet(o.scenario))
        return writeGame(parser, o, out);
    sc::loggen::ScenarioOptions s;
    const QString name = parser.value(o.scenario);
    if (!scenarioOptions(parser, o, s) || !sc::loggen::scenarioNames().contains(name)) {
        err << kUsage << "scenarios: " << sc::loggen::scenarioNames().join(QStringLiteral(", "))
            << '\n';
        return 2;
    }
    QString error;
    if (!sc::loggen::writeScenario(name, out, s, &error)) {
        err << "sc-loggen: " << error << '\n';
        return 1;
    }
    return 0;
}
