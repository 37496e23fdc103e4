// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/io/memoryio.h"

#include "engine/io/messagetext.h"
#include "engine/io/xmldocumentreader.h"
#include "engine/io/xmldocumentwriter.h"
#include "engine/selection/actioncontext.h"

#include <QHash>

namespace sc {

namespace {

using Presence = XmlDocumentReader::Presence;
constexpr Presence kRequired = Presence::Required;

/// Names must be non-empty and unique within their parent; @p lines maps
/// each name seen to the line it was first seen on.
bool checkName(XmlDocumentReader &r, const QString &name, QStringView what,
               QHash<QString, qint64> &lines, const QString &within)
{
    if (name.isEmpty()) {
        r.error(QStringLiteral("%1 with an empty %2").arg(r.elementLabel(), what));
        return false;
    }
    if (const auto first = lines.constFind(name); first != lines.constEnd()) {
        r.error(QStringLiteral("%1 %2 is given twice%3 (first on line %4)")
                    .arg(what, quoted(name), within, QString::number(*first)));
        return false;
    }
    lines.insert(name, r.position().line);
    return true;
}

/// One count: a whole number in format 1; in format 2 any number, as
/// forgetting leaves fractions.
bool readCount(XmlDocumentReader &r, QStringView name, double *out, int format)
{
    if (format >= CoachMemory::kContextFormat)
        return r.readNumber(name, out, kRequired, 0, Record::kMaxCount);
    qint64 whole = 0;
    if (!r.readInteger(name, &whole, kRequired, 0, qint64(Record::kMaxCount)))
        return false;
    *out = double(whole);
    return true;
}

/// A context key (holding '@') in an action expert's table must be one of
/// the forms of actioncontext.h, of that expert's kind, in format 2.
bool checkContextKey(XmlDocumentReader &r, const QString &expert, const QString &key, int format)
{
    const bool actionExpert = expert == u"dribble" || expert == u"pass" || expert == u"goalshot";
    if (!actionExpert || !ContextKey::looksLike(key))
        return true;
    if (format < CoachMemory::kContextFormat) {
        r.error(QStringLiteral("record %1 in expert %2 is a context record, which needs "
                               "<coachmemory format=\"2\">")
                    .arg(quoted(key), quoted(expert)));
        return false;
    }
    const auto parsed = ContextKey::parse(key);
    if (!parsed || actionKindName(parsed->kind) != expert) {
        r.error(QStringLiteral("record key %1 in expert %2: expected %3 with regions 1-80")
                    .arg(quoted(key), quoted(expert),
                         expert == u"pass" ? QStringLiteral("'pass@FROM>TO'")
                                           : QStringLiteral("'%1@REGION'").arg(expert)));
        return false;
    }
    return true;
}

void readExpert(XmlDocumentReader &r, CoachMemory &memory, QHash<QString, qint64> &experts,
                int format)
{
    r.checkAttributes({u"name"});
    QString expert;
    const bool named = r.readString(u"name", &expert, kRequired) &&
                       checkName(r, expert, u"expert", experts, QString());
    QHash<QString, qint64> keys;
    r.readChildren(u"record", [&] {
        r.checkAttributes({u"key", u"success", u"failure"});
        QString key;
        Record record;
        const bool keyed = r.readString(u"key", &key, kRequired);
        const bool success = readCount(r, u"success", &record.success, format);
        const bool failure = readCount(r, u"failure", &record.failure, format);
        if (keyed &&
            checkName(r, key, u"record", keys,
                      QStringLiteral(" in expert %1").arg(quoted(expert))) &&
            checkContextKey(r, expert, key, format) && success && failure && named)
            memory.recordRef(expert, key) = record;
        r.readEmptyElement();
    });
}

/// Format 1 (docs/formats.md, "4. Coach memory") or 2 (context records, fractional counts).
int readFormat(XmlDocumentReader &r)
{
    QString text;
    if (!r.readString(u"format", &text, kRequired))
        return CoachMemory::kFormat;
    if (text == QString::number(CoachMemory::kContextFormat))
        return CoachMemory::kContextFormat;
    if (text != QString::number(CoachMemory::kFormat))
        r.error(QStringLiteral("unsupported format %1 (this version reads formats 1 and 2)")
                    .arg(quoted(text)));
    return CoachMemory::kFormat;
}

} // namespace

MemoryReadResult readMemory(const QByteArray &data, const QString &fileName)
{
    auto [memory, diagnostics] =
        readXmlDocument<CoachMemory>(data, fileName, [](XmlDocumentReader &r) {
            CoachMemory memory;
            if (!r.readRootElement(u"coachmemory"))
                return memory;
            r.checkAttributes({u"format"});
            const int format = readFormat(r);
            QHash<QString, qint64> experts;
            r.readChildren(u"expert", [&] { readExpert(r, memory, experts, format); });
            r.finish();
            return memory;
        });
    return {std::move(memory), std::move(diagnostics)};
}

MemoryReadResult readMemoryFile(const QString &path)
{
    MemoryReadResult result;
    bool missing = false;
    if (const auto data = XmlDocumentReader::readFile(path, &result.diagnostics, &missing))
        return readMemory(*data, path);
    if (missing) { // nothing learnt yet
        result.diagnostics.clear();
        result.value = CoachMemory{};
    }
    return result;
}

int memoryFormat(const CoachMemory &memory)
{
    if (hasContextRecords(memory))
        return CoachMemory::kContextFormat;
    for (const auto &table : memory.tables())
        for (const Record &record : table)
            if (!record.isWhole())
                return CoachMemory::kContextFormat;
    return CoachMemory::kFormat;
}

QByteArray writeMemory(const CoachMemory &memory)
{
    XmlDocumentWriter w;
    w.startElement(QStringLiteral("coachmemory"));
    w.attribute(QStringLiteral("format"), memoryFormat(memory));
    for (auto expert = memory.tables().cbegin(); expert != memory.tables().cend(); ++expert) {
        if (expert->isEmpty()) // would read back as no expert at all
            continue;
        w.startElement(QStringLiteral("expert"));
        w.attribute(QStringLiteral("name"), expert.key());
        for (auto record = expert->cbegin(); record != expert->cend(); ++record) {
            w.emptyElement(QStringLiteral("record"));
            w.attribute(QStringLiteral("key"), record.key());
            w.attribute(QStringLiteral("success"), record->success);
            w.attribute(QStringLiteral("failure"), record->failure);
        }
        w.endElement();
    }
    return w.finish();
}

} // namespace sc
