// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/io/xmldocumentwriter.h"

#include <QLocale>

#include <cmath>

namespace sc {

namespace {

bool isXmlCharacter(char32_t c)
{
    return c == u'\t' || c == u'\n' || c == u'\r' || (c >= 0x20 && c <= 0xD7FF) ||
           (c >= 0xE000 && c <= 0xFFFD) || (c >= 0x10000 && c <= 0x10FFFF);
}

/// @p text without the characters an XML document cannot hold (control
/// characters, unpaired surrogates); the text itself when it has none.
QString xmlSafe(const QString &text)
{
    const auto bad = [](QStringView t, qsizetype i, qsizetype *length) {
        const char16_t c = t[i].unicode();
        *length = 1;
        if (QChar::isHighSurrogate(c) && i + 1 < t.size() &&
            QChar::isLowSurrogate(t[i + 1].unicode())) {
            *length = 2;
            return false;
        }
        return QChar::isSurrogate(c) || !isXmlCharacter(c);
    };
    qsizetype length = 1;
    qsizetype i = 0;
    while (i < text.size() && !bad(text, i, &length))
        i += length;
    if (i == text.size())
        return text;
    QString out = text.first(i);
    for (; i < text.size(); i += length)
        if (!bad(text, i, &length))
            out += QStringView(text).sliced(i, length);
    return out;
}

} // namespace

XmlDocumentWriter::XmlDocumentWriter() : mXml(&mData)
{
    mXml.setAutoFormatting(true);
    mXml.setAutoFormattingIndent(2);
    mXml.writeStartDocument();
}

void XmlDocumentWriter::attribute(const QString &name, const QString &value)
{
    // QXmlStreamWriter escapes tab, newline and carriage return in attributes.
    mXml.writeAttribute(name, xmlSafe(value));
}

void XmlDocumentWriter::attribute(const QString &name, double value)
{
    mXml.writeAttribute(name, formatNumber(value));
}

void XmlDocumentWriter::attribute(const QString &name, qint64 value)
{
    mXml.writeAttribute(name, QString::number(value));
}

void XmlDocumentWriter::textElement(const QString &name, const QString &text)
{
    // A literal carriage return would come back as a line feed (XML
    // normalises line ends); a character reference comes back as itself.
    const QString safe = xmlSafe(text);
    mXml.writeStartElement(name);
    qsizetype from = 0;
    for (qsizetype cr = safe.indexOf(u'\r'); cr >= 0; cr = safe.indexOf(u'\r', from)) {
        if (cr > from)
            mXml.writeCharacters(safe.sliced(from, cr - from));
        mXml.writeEntityReference(QStringLiteral("#13"));
        from = cr + 1;
    }
    if (from < safe.size() || safe.isEmpty())
        mXml.writeCharacters(safe.sliced(from));
    mXml.writeEndElement();
}

QByteArray XmlDocumentWriter::finish()
{
    mXml.writeEndDocument();
    return mData;
}

QString XmlDocumentWriter::formatNumber(double value)
{
    if (value == 0)
        return QStringLiteral("0");
    if (std::abs(value) < 1e15 && value == std::trunc(value))
        return QString::number(qint64(value));
    return QString::number(value, 'f', QLocale::FloatingPointShortest);
}

} // namespace sc
