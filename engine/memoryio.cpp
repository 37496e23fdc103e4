// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/memoryio.h"

#include "engine/messagetext.h"
#include "engine/xmldocumentreader.h"
#include "engine/xmldocumentwriter.h"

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

void readExpert(XmlDocumentReader &r, CoachMemory &memory, QHash<QString, qint64> &experts)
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
        const bool success =
            r.readInteger(u"success", &record.success, kRequired, 0, Record::kMaxCount);
        const bool failure =
            r.readInteger(u"failure", &record.failure, kRequired, 0, Record::kMaxCount);
        if (keyed &&
            checkName(r, key, u"record", keys,
                      QStringLiteral(" in expert %1").arg(quoted(expert))) &&
            success && failure && named)
            memory.recordRef(expert, key) = record;
        r.readEmptyElement();
    });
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
            r.checkFormat(CoachMemory::kFormat, kRequired);
            QHash<QString, qint64> experts;
            r.readChildren(u"expert", [&] { readExpert(r, memory, experts); });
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
        result.memory = CoachMemory{};
    }
    return result;
}

QByteArray writeMemory(const CoachMemory &memory)
{
    XmlDocumentWriter w;
    w.startElement(QStringLiteral("coachmemory"));
    w.attribute(QStringLiteral("format"), CoachMemory::kFormat);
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
