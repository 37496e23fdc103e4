// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/coach/command.h"

namespace sc::cli {

Command makeCommand(QString name, QString synopsis, QString summary, RunCommand run)
{
    Command c{std::move(name), std::move(synopsis), std::move(summary), {}, {}};
    c.run = [c, run](const QStringList &args, Io &io) { return run(c, args, io); };
    return c;
}

QCommandLineOption jsonOption(const QString &help)
{
    return {QStringLiteral("json"), help};
}

int usageError(const Command &command, const QString &message, Io &io)
{
    io.err << "coach " << command.name << ": " << message << '\n'
           << "Usage: coach " << command.name << ' ' << command.synopsis << '\n'
           << "Run 'coach " << command.name << " --help' for more.\n";
    return UsageError;
}

int parseArguments(QCommandLineParser &parser, const Command &command, const QStringList &args,
                   Io &io, int minPositional, int maxPositional)
{
    parser.setApplicationDescription(command.summary);
    parser.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
    const QCommandLineOption help({QStringLiteral("h"), QStringLiteral("help")},
                                  QStringLiteral("Show this help."));
    parser.addOption(help);
    if (!parser.parse(QStringList{QStringLiteral("coach ") + command.name} + args))
        return usageError(command, parser.errorText(), io);
    if (parser.isSet(help)) {
        io.out << "Usage: coach " << command.name << ' ' << command.synopsis << "\n\n"
               << command.summary << "\n\n";
        // helpText() starts with its own usage line naming the parser's
        // program; the options part is what we want.
        const QString text = parser.helpText();
        const qsizetype options = text.indexOf(u"Options:");
        io.out << (options >= 0 ? text.mid(options) : text);
        return Done;
    }
    const qsizetype n = parser.positionalArguments().size();
    if (n < minPositional)
        return usageError(command, QStringLiteral("missing arguments"), io);
    if (maxPositional >= 0 && n > maxPositional)
        return usageError(command,
                          QStringLiteral("unexpected argument '%1'")
                              .arg(parser.positionalArguments().at(maxPositional)),
                          io);
    return -1;
}

} // namespace sc::cli
