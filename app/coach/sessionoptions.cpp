// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/coach/sessionoptions.h"

#include "app/coach/inputs.h"

namespace sc::cli {

namespace {

bool readSelection(const QString &text, CoachOptions &o, QString *error)
{
    const auto rule = parseSelectionRule(text);
    if (!rule) {
        *error = QStringLiteral("--selection takes proportional, thompson or greedy-mode, not '%1'")
                     .arg(text);
        return false;
    }
    o.selection = *rule;
    return true;
}

bool readDiscount(const QString &text, CoachOptions &o, QString *error)
{
    bool ok = false;
    const double g = text.toDouble(&ok);
    if (!ok || !(g > 0 && g <= 1)) {
        *error = QStringLiteral("--discount takes a number G with 0 < G <= 1, not '%1'").arg(text);
        return false;
    }
    o.discount = g;
    return true;
}

bool readSharpen(const QString &text, CoachOptions &o, QString *error)
{
    bool ok = false;
    const double n = text.toDouble(&ok);
    if (!ok || !(n >= 0 && n <= 1e9)) {
        *error = QStringLiteral("--sharpen takes a number of plays N with 0 <= N <= 1e9 (0: off), "
                                "not '%1'")
                     .arg(text);
        return false;
    }
    o.sharpen = n;
    return true;
}

bool readSamples(const QString &text, CoachOptions &o, QString *error)
{
    const auto n = parseCount(text, QStringLiteral("samples"), 1, error);
    if (!n)
        return false;
    if (*n > 10'000'000) {
        *error = QStringLiteral("--samples takes at most 10000000");
        return false;
    }
    o.samples = int(*n);
    return true;
}

} // namespace

SessionOptions::SessionOptions(const QString &jsonHelp) : json(jsonOption(jsonHelp)) {}

void SessionOptions::addMemoryOptions(QCommandLineParser &parser, Coaching coaching)
{
    parser.addOption(memory);
    mHasMemory = true;
    if (coaching != Coaching::Adaptive)
        return;
    addCoachingOptions(parser);
    mHasCoaching = true;
}

void SessionOptions::addCoachingOptions(QCommandLineParser &parser) const
{
    for (const auto &o : {successFactor, failureFactor, selection, context, discount, detectChange,
                          sharpen, samples, adaptive})
        parser.addOption(o);
}

int SessionOptions::parsePlanbaseAndSituation(QCommandLineParser &parser, const Command &self,
                                              const QStringList &args, Io &io,
                                              const QString &situationHelp)
{
    parser.addPositionalArgument(QStringLiteral("PLANBASE"), QStringLiteral("The planbase."));
    parser.addPositionalArgument(QStringLiteral("SITUATION"), situationHelp);
    return parseArguments(parser, self, args, io, 2, 2);
}

int SessionOptions::parse(QCommandLineParser &parser, const Command &self, const QStringList &args,
                          Io &io, const QString &situationHelp)
{
    if (const int code = parsePlanbaseAndSituation(parser, self, args, io, situationHelp);
        code >= 0)
        return code;
    if (const QString error = readCoachOptions(parser); !error.isEmpty())
        return usageError(self, error, io);
    return -1;
}

QString SessionOptions::readCoachOptions(const QCommandLineParser &parser)
{
    if (!mHasCoaching)
        return {};
    QString error;
    const std::optional<CoachOptions> read = readAdaptive(parser, &error);
    if (!read)
        return error;
    mCoachOptions = *read;
    return {};
}

std::unique_ptr<Session> SessionOptions::open(const QCommandLineParser &parser, Io &io,
                                              CheckOptions checks) const
{
    const QStringList pos = parser.positionalArguments();
    auto session =
        Session::open(pos[0], pos[1], mHasMemory ? parser.value(memory) : QString(), io, checks);
    if (session && mHasCoaching)
        session->coach->setOptions(mCoachOptions);
    return session;
}

std::optional<CoachOptions> SessionOptions::readAdaptive(const QCommandLineParser &parser,
                                                         QString *error) const
{
    CoachOptions o = parser.isSet(adaptive) ? CoachOptions::adaptive() : CoachOptions{};
    const std::optional<Factors> f = factors(parser, o.factors, error);
    if (!f)
        return std::nullopt;
    o.factors = *f;
    if (parser.isSet(selection) && !readSelection(parser.value(selection), o, error))
        return std::nullopt;
    if (parser.isSet(context))
        o.context = true;
    if (parser.isSet(detectChange))
        o.detectChange = true;
    if (parser.isSet(discount) && !readDiscount(parser.value(discount), o, error))
        return std::nullopt;
    if (parser.isSet(sharpen) && !readSharpen(parser.value(sharpen), o, error))
        return std::nullopt;
    if (parser.isSet(samples) && !readSamples(parser.value(samples), o, error))
        return std::nullopt;
    return o;
}

std::optional<Factors> SessionOptions::factors(const QCommandLineParser &parser, Factors f,
                                               QString *error) const
{
    const std::pair<const QCommandLineOption *, double *> given[] = {{&successFactor, &f.success},
                                                                     {&failureFactor, &f.failure}};
    for (const auto &[option, into] : given) {
        if (!parser.isSet(*option))
            continue;
        const auto v = parseFactor(parser.value(*option), option->names().constFirst(), error);
        if (!v)
            return std::nullopt;
        *into = *v;
    }
    return f;
}

} // namespace sc::cli
