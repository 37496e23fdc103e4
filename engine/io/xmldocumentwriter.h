// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>
#include <QString>
#include <QXmlStreamWriter>

namespace sc {

/// QXmlStreamWriter set up the way every document of the engine is written:
/// UTF-8 with an XML declaration, two-space indentation, numbers without
/// trailing zeros, and text that always reads back as written (characters
/// XML cannot hold are dropped, carriage returns escaped).
class XmlDocumentWriter
{
public:
    XmlDocumentWriter();

    void startElement(const QString &name) { mXml.writeStartElement(name); }
    void endElement() { mXml.writeEndElement(); }
    void emptyElement(const QString &name) { mXml.writeEmptyElement(name); }
    void attribute(const QString &name, const QString &value);
    void attribute(const QString &name, double value);
    void attribute(const QString &name, qint64 value);
    void attribute(const QString &name, int value) { attribute(name, qint64(value)); }
    void textElement(const QString &name, const QString &text);

    /// Closes every open element and returns the document.
    QByteArray finish();

    /// The shortest text that reads back as @p value: "200", "0.6", "-1200.5".
    static QString formatNumber(double value);

private:
    QByteArray mData;
    QXmlStreamWriter mXml;
};

} // namespace sc
