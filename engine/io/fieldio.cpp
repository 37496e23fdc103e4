// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/io/fieldio.h"

#include "engine/io/messagetext.h"
#include "engine/io/xmldocumentreader.h"
#include "engine/io/xmldocumentwriter.h"

namespace sc {

namespace {

struct FieldAttribute
{
    QStringView name;
    double Field::*member;
    bool required;
};

// In the order they are written.
constexpr FieldAttribute kAttributes[] = {
    {u"length", &Field::length, true},
    {u"width", &Field::width, true},
    {u"goal-width", &Field::goalWidth, false},
    {u"goal-depth", &Field::goalDepth, false},
    {u"defense-depth", &Field::defenseDepth, false},
    {u"defense-width", &Field::defenseWidth, false},
    {u"center-radius", &Field::centerRadius, false},
};

} // namespace

std::optional<Field> readFieldElement(XmlDocumentReader &reader)
{
    using Presence = XmlDocumentReader::Presence;
    reader.checkAttributes({u"length", u"width", u"goal-width", u"goal-depth", u"defense-depth",
                            u"defense-width", u"center-radius"});
    Field field;
    for (const FieldAttribute &a : kAttributes) {
        double value = 0;
        if (!reader.readNumber(a.name, &value,
                               a.required ? Presence::Required : Presence::Optional))
            continue;
        // Length and width divide every position into regions: bounded on
        // both sides, so that no region is absurdly small or large. The
        // rest only draws.
        const bool inRange = a.required ? value >= Field::kMinSize && value <= Field::kMaxSize
                                        : value > 0 && value <= Field::kMaxSize;
        if (!inRange) {
            const QString range = a.required
                                      ? QStringLiteral("from %1 to %2")
                                            .arg(XmlDocumentWriter::formatNumber(Field::kMinSize),
                                                 XmlDocumentWriter::formatNumber(Field::kMaxSize))
                                      : QStringLiteral("> 0 and at most %1")
                                            .arg(XmlDocumentWriter::formatNumber(Field::kMaxSize));
            reader.error(QStringLiteral("attribute %1 on <field>: expected a size %2, got %3")
                             .arg(quoted(a.name), range, QString::number(value)));
            continue;
        }
        field.*a.member = value;
    }
    reader.readEmptyElement();
    if (field == Field{})
        return std::nullopt;
    return field;
}

void writeFieldElement(XmlDocumentWriter &writer, const std::optional<Field> &field)
{
    static const Field kDefault;
    if (!field || *field == kDefault)
        return;
    writer.emptyElement(QStringLiteral("field"));
    for (const FieldAttribute &a : kAttributes) {
        if (a.required || (*field).*a.member != kDefault.*a.member)
            writer.attribute(a.name.toString(), (*field).*a.member);
    }
}

} // namespace sc
