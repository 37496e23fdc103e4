// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/io/xmldocumentreader.h"

#include "engine/io/messagetext.h"

#include <QFile>
#include <QFileInfo>

#include <algorithm>
#include <bit>
#include <climits>
#include <cmath>

namespace sc {

namespace {

// The parser gets UTF-8 in pieces: it then never holds the whole document
// decoded at once, which saves time (page faults) and memory.
constexpr qsizetype kChunkSize = qsizetype(64) * 1024;

QString joined(std::initializer_list<QStringView> names)
{
    QString out;
    for (const QStringView n : names) {
        if (!out.isEmpty())
            out += QStringLiteral(", ");
        out += n;
    }
    return out;
}

} // namespace

std::optional<QByteArray> XmlDocumentReader::readFile(const QString &path, Diagnostics *diagnostics,
                                                      bool *missing)
{
    const auto fail = [&](const QString &message) -> std::optional<QByteArray> {
        diagnostics->push_back({path, 1, 1, message});
        return std::nullopt;
    };
    const QFileInfo info(path);
    if (missing)
        *missing = !info.exists();
    if (!info.exists())
        return fail(QStringLiteral("the file does not exist"));
    if (info.isDir())
        return fail(QStringLiteral("this is a directory, not a file"));
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return fail(QStringLiteral("cannot open the file: %1").arg(file.errorString()));
    // Checked before reading; and a pipe or device, which has no size, is
    // read no further than one byte past the limit.
    if (file.size() > XmlSource::kMaxSize)
        return fail(XmlSource::tooLargeMessage(file.size()));
    const qint64 wanted = file.isSequential() ? XmlSource::kMaxSize : file.size();
    QByteArray data = file.read(wanted + 1);
    if (file.error() != QFileDevice::NoError)
        return fail(QStringLiteral("cannot read the file: %1").arg(file.errorString()));
    if (data.size() > XmlSource::kMaxSize)
        return fail(QStringLiteral("the file is larger than the limit of %1 MiB")
                        .arg(XmlSource::kMaxSize / (qsizetype(1024) * 1024)));
    return data;
}

XmlDocumentReader::XmlDocumentReader(const QByteArray &data, const QString &fileName)
    : mFileName(fileName), mSource(data)
{
    // Namespaces are not part of the formats; with processing off, a prefix
    // is just part of an (unknown) name and xmlns an (unknown) attribute.
    mXml.setNamespaceProcessing(false);
    if (mSource.problem().isEmpty() && !mSource.isUtf8())
        mXml.addData(mSource.text()); // UTF-8 is fed in pieces by next()
}

bool XmlDocumentReader::next()
{
    if (mStopped)
        return false;
    // Share no attribute list with the parser when it moves on, or it copies.
    mAttributes = QXmlStreamAttributes();
    for (;;) {
        if (mXml.readNext() != QXmlStreamReader::Invalid)
            return true;
        const QByteArrayView utf8 = mSource.utf8();
        if (mXml.error() == QXmlStreamReader::PrematureEndOfDocumentError && mSource.isUtf8() &&
            mFed < utf8.size()) {
            const qsizetype n = std::min(kChunkSize, utf8.size() - mFed);
            mXml.addData(utf8.sliced(mFed, n).toByteArray());
            mFed += n;
            continue;
        }
        QString text = mXml.errorString();
        if (text.endsWith(u'.'))
            text.chop(1);
        if (!text.isEmpty())
            text[0] = text[0].toLower();
        stop({mXml.lineNumber(), std::max<qint64>(1, mXml.columnNumber())},
             QStringLiteral("not well-formed XML: %1").arg(text));
        return false;
    }
}

void XmlDocumentReader::enterElement()
{
    mElementEnd = mMarkupEnd = mXml.characterOffset();
    mAttributes = mXml.attributes();
    mRejected.clear();
    if (size_t(mDepth) == mOpen.size())
        mOpen.emplace_back();
    const QStringView n = mXml.name();
    mOpen[mDepth++].setUnicode(n.data(), n.size()); // reuses the buffer: no allocation
}

void XmlDocumentReader::leaveElement()
{
    mMarkupEnd = mXml.characterOffset();
    if (mDepth > 0)
        --mDepth;
}

bool XmlDocumentReader::readRootElement(QStringView name)
{
    if (!mSource.problem().isEmpty()) {
        stop(mSource.problemPosition(), mSource.problem());
        return false;
    }
    while (next()) {
        switch (mXml.tokenType()) {
        case QXmlStreamReader::DTD: // XmlSource refuses these first; this is the backstop
            stop(mSource.textStart(0),
                 QStringLiteral("document type declarations are not allowed"));
            return false;
        case QXmlStreamReader::StartElement:
            enterElement();
            if (mXml.name() != name) {
                stop(position(), QStringLiteral("the root element is <%1>; expected <%2>")
                                     .arg(mXml.name(), name));
                return false;
            }
            return true;
        default: // the XML declaration, comments, processing instructions
            break;
        }
    }
    return false;
}

bool XmlDocumentReader::readNextChild()
{
    while (next()) {
        switch (mXml.tokenType()) {
        case QXmlStreamReader::StartElement:
            enterElement();
            return true;
        case QXmlStreamReader::EndElement:
            leaveElement();
            return false;
        case QXmlStreamReader::Characters:
            if (!mXml.isWhitespace()) {
                error(mSource.textStart(mMarkupEnd),
                      QStringLiteral("unexpected text %1 in <%2>")
                          .arg(quoted(mXml.text().trimmed()), mOpen[mDepth - 1]));
            }
            break;
        case QXmlStreamReader::Comment:
        case QXmlStreamReader::ProcessingInstruction:
            mMarkupEnd = mXml.characterOffset();
            break;
        case QXmlStreamReader::EndDocument:
            return false;
        default:
            break;
        }
    }
    return false;
}

QString XmlDocumentReader::readText()
{
    QString text;
    while (next()) {
        switch (mXml.tokenType()) {
        case QXmlStreamReader::Characters:
            text += mXml.text();
            break;
        case QXmlStreamReader::StartElement:
            enterElement();
            error(QStringLiteral("unknown element <%1> in <%2>, which holds only text")
                      .arg(mOpen[mDepth - 1], mOpen[mDepth - 2]));
            skipElement();
            break;
        case QXmlStreamReader::EndElement:
            leaveElement();
            return text;
        default:
            break;
        }
    }
    return text;
}

void XmlDocumentReader::readEmptyElement()
{
    while (readNextChild()) {
        error(QStringLiteral("unknown element <%1> in <%2>, which takes no child elements")
                  .arg(mOpen[mDepth - 1], mOpen[mDepth - 2]));
        skipElement();
    }
}

void XmlDocumentReader::unknownElement(QStringView allowed)
{
    error(QStringLiteral("unknown element <%1> in <%2> (allowed: %3)")
              .arg(mOpen[mDepth - 1], mOpen[mDepth - 2], allowed));
    skipElement();
}

void XmlDocumentReader::repeatedElement()
{
    error(QStringLiteral("a second <%1> in <%2>; it may appear only once")
              .arg(mOpen[mDepth - 1], mOpen[mDepth - 2]));
    skipElement();
}

void XmlDocumentReader::skipElement()
{
    // A loop with a counter, not recursion; and a limit, because the parser
    // keeps a stack entry for every open element.
    int depth = 1;
    while (next()) {
        switch (mXml.tokenType()) {
        case QXmlStreamReader::StartElement:
            if (mDepth + ++depth - 1 > kMaxDepth) { // the skipped element is in both
                stop(mSource.tagStart(mXml.characterOffset()),
                     QStringLiteral("elements nest more than %1 levels deep").arg(kMaxDepth));
                return;
            }
            break;
        case QXmlStreamReader::EndElement:
            if (--depth == 0) {
                leaveElement();
                return;
            }
            break;
        default:
            break;
        }
    }
}

void XmlDocumentReader::finish()
{
    if (mStopped)
        return;
    // In incremental mode the parser ends the document at the root's end
    // tag; give it all the rest so that trailing content is checked.
    const QByteArrayView utf8 = mSource.utf8();
    if (mSource.isUtf8() && mFed < utf8.size()) {
        mXml.addData(utf8.sliced(mFed).toByteArray());
        mFed = utf8.size();
    }
    while (next()) {
        if (mXml.tokenType() == QXmlStreamReader::EndDocument)
            return;
    }
}

QString XmlDocumentReader::elementLabel() const
{
    return QStringLiteral("<%1>").arg(mDepth > 0 ? mOpen[mDepth - 1] : QString());
}

QString XmlDocumentReader::attributeLabel(QStringView name) const
{
    return QStringLiteral("attribute %1 on %2").arg(quoted(name), elementLabel());
}

void XmlDocumentReader::checkAttributes(std::initializer_list<QStringView> allowed)
{
    for (const QXmlStreamAttribute &a : std::as_const(mAttributes)) {
        const QStringView name = a.qualifiedName();
        if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
            if (allowed.size() == 0) {
                error(QStringLiteral("unknown attribute %1 on %2, which takes no attributes")
                          .arg(quoted(name), elementLabel()));
            } else {
                error(QStringLiteral("unknown attribute %1 on %2 (allowed: %3)")
                          .arg(quoted(name), elementLabel(), joined(allowed)));
            }
        } else if (a.value().size() > kMaxAttributeLength) {
            error(QStringLiteral("%1 is %2 characters long (the limit is %3)")
                      .arg(attributeLabel(name), QString::number(a.value().size()),
                           QString::number(kMaxAttributeLength)));
            mRejected.push_back(name);
        }
    }
}

bool XmlDocumentReader::hasAttribute(QStringView name) const
{
    return std::any_of(mAttributes.begin(), mAttributes.end(),
                       [&](const QXmlStreamAttribute &a) { return a.qualifiedName() == name; });
}

std::optional<QStringView> XmlDocumentReader::attributeValue(QStringView name, Presence presence)
{
    for (const QXmlStreamAttribute &a : std::as_const(mAttributes)) {
        if (a.qualifiedName() == name) {
            if (std::find(mRejected.begin(), mRejected.end(), name) != mRejected.end())
                return std::nullopt;
            return a.value();
        }
    }
    if (presence == Presence::Required)
        error(QStringLiteral("missing attribute %1 on %2").arg(quoted(name), elementLabel()));
    return std::nullopt;
}

bool XmlDocumentReader::readString(QStringView name, QString *out, Presence presence)
{
    const auto value = attributeValue(name, presence);
    if (value)
        *out = value->toString();
    return value.has_value();
}

bool XmlDocumentReader::readNumber(QStringView name, double *out, Presence presence, double minimum,
                                   double maximum)
{
    const auto value = attributeValue(name, presence);
    if (!value)
        return false;
    bool ok = false;
    const double number = value->toDouble(&ok);
    if (!ok || !std::isfinite(number)) {
        error(QStringLiteral("%1: expected a number, got %2")
                  .arg(attributeLabel(name), quoted(*value)));
        return false;
    }
    if (number < minimum || number > maximum) {
        error(QStringLiteral("%1: expected a number from %2 to %3, got %4")
                  .arg(attributeLabel(name), QString::number(minimum), QString::number(maximum),
                       quoted(*value)));
        return false;
    }
    *out = number == 0 ? 0.0 : number; // no "-0"
    return true;
}

bool XmlDocumentReader::readInteger(QStringView name, qint64 *out, Presence presence,
                                    qint64 minimum, qint64 maximum)
{
    const auto value = attributeValue(name, presence);
    if (!value)
        return false;
    bool ok = false;
    const qint64 number = value->toLongLong(&ok);
    if (!ok || number < minimum || number > maximum) {
        const QString expected =
            maximum != kMaxInteger
                ? QStringLiteral("a whole number from %1 to %2").arg(minimum).arg(maximum)
            : minimum == kAnyInteger ? QStringLiteral("a whole number")
                                     : QStringLiteral("a whole number >= %1").arg(minimum);
        error(QStringLiteral("%1: expected %2, got %3")
                  .arg(attributeLabel(name), expected, quoted(*value)));
        return false;
    }
    *out = number;
    return true;
}

bool XmlDocumentReader::readInteger(QStringView name, int *out, Presence presence, qint64 minimum)
{
    qint64 number = 0;
    if (!readInteger(name, &number, presence, minimum))
        return false;
    if (number > INT_MAX || number < INT_MIN) {
        error(QStringLiteral("%1: %2 is too large")
                  .arg(attributeLabel(name), QString::number(number)));
        return false;
    }
    *out = int(number);
    return true;
}

bool XmlDocumentReader::readRegions(QStringView name, RegionSet *out, Presence presence)
{
    const auto value = attributeValue(name, presence);
    if (!value)
        return false;
    QString why;
    const auto regions = RegionSet::parse(*value, &why);
    if (!regions) {
        if (why.size() > 100) // RegionSet quotes the bad token whole
            why = QStringLiteral("expected region numbers 1-%1, got %2")
                      .arg(QString::number(kRegionCount), quoted(*value));
        error(QStringLiteral("%1: %2").arg(attributeLabel(name), why));
        return false;
    }
    *out = *regions;
    return true;
}

bool XmlDocumentReader::readGameStates(QStringView name, GameStates *out, Presence presence,
                                       bool single)
{
    const auto value = attributeValue(name, presence);
    if (!value)
        return false;
    QString bad;
    const auto states = GameStates::parse(*value, &bad);
    if (!states) {
        error(QStringLiteral("%1: unknown game state %2 (expected one of %3)")
                  .arg(attributeLabel(name), quoted(bad), gameStateNames()));
        return false;
    }
    const int count = std::popcount(states->bits());
    if (count == 0 || (single && count > 1)) {
        error(QStringLiteral("%1: expected %2, got %3")
                  .arg(attributeLabel(name),
                       single ? QStringLiteral("one game state") : QStringLiteral("game states"),
                       quoted(*value)));
        return false;
    }
    *out = *states;
    return true;
}

void XmlDocumentReader::checkFormat(int format, Presence presence)
{
    const auto value = attributeValue(u"format", presence);
    if (value && *value != QString::number(format)) {
        error(QStringLiteral("unsupported format %1 (this version reads format %2)")
                  .arg(quoted(*value), QString::number(format)));
    }
}

void XmlDocumentReader::error(SourcePosition where, const QString &message)
{
    if (mStopped)
        return;
    ++mErrorCount;
    mDiagnostics.push_back({mFileName, where.line, where.column, message});
    if (int(mDiagnostics.size()) > kMaxDiagnostics)
        mStopped = true; // finalize() says so
}

void XmlDocumentReader::warning(SourcePosition where, const QString &message)
{
    if (mStopped)
        return;
    mDiagnostics.push_back(
        {mFileName, where.line, where.column, message, Diagnostic::Severity::Warning});
    if (int(mDiagnostics.size()) > kMaxDiagnostics)
        mStopped = true;
}

void XmlDocumentReader::stop(SourcePosition where, const QString &message)
{
    if (mStopped)
        return;
    ++mErrorCount;
    mDiagnostics.push_back({mFileName, where.line, where.column, message});
    mStopped = true;
}

void XmlDocumentReader::finalize(Diagnostics &diagnostics)
{
    std::stable_sort(diagnostics.begin(), diagnostics.end(),
                     [](const Diagnostic &a, const Diagnostic &b) {
                         return std::pair(a.line, a.column) < std::pair(b.line, b.column);
                     });
    if (int(diagnostics.size()) > kMaxDiagnostics) {
        diagnostics.resize(kMaxDiagnostics + 1);
        diagnostics.back().message =
            QStringLiteral("too many errors; stopped after %1").arg(kMaxDiagnostics);
    }
}

} // namespace sc
