// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/io/diagnostic.h"
#include "engine/io/xmlsource.h"
#include "engine/model/gamestate.h"
#include "engine/model/regionset.h"

#include <QXmlStreamReader>

#include <initializer_list>
#include <limits>
#include <optional>

namespace sc {

/// The strict core every document reader of the engine shares: it turns
/// QXmlStreamReader's token stream into "next child element" steps, and
/// turns every problem into one Diagnostic at the start tag it concerns.
///
/// Readers loop on readNextChild(), check the attributes of each element
/// with checkAttributes() and the typed read*() helpers, and hand unknown
/// elements to unknownElement(). Attribute and content problems are
/// collected and reading goes on; a well-formedness error, a refused
/// document (size, encoding, DTD, wrong root) or too many errors end it:
/// every read function then returns false and the loops unwind.
/// Nothing recurses: the depth of the tree the readers walk is fixed by the
/// formats, and skipped elements are walked with a counter and refused past
/// kMaxDepth.
class XmlDocumentReader
{
public:
    static constexpr int kMaxDiagnostics = 100;
    static constexpr qsizetype kMaxAttributeLength = 4096;
    static constexpr int kMaxDepth = 32;

    enum class Presence
    {
        Optional,
        Required
    };

    /// Reads a whole file of at most XmlSource::kMaxSize bytes (the size is
    /// checked before reading). On failure adds one diagnostic and returns
    /// nullopt; @p missing (if given) tells whether the file does not exist.
    static std::optional<QByteArray> readFile(const QString &path, Diagnostics *diagnostics,
                                              bool *missing = nullptr);

    XmlDocumentReader(const QByteArray &data, const QString &fileName);

    /// Reads up to the root element's start tag; false (with a diagnostic)
    /// if the document cannot be read or its root is not <@p name>.
    bool readRootElement(QStringView name);
    /// Moves to the next child element of the current element; false at its
    /// end tag or when reading has stopped. Text other than white space
    /// between children is reported.
    bool readNextChild();
    /// The text of a text-only element; child elements are reported.
    QString readText();
    /// Reads to the end of an element that must be empty, reporting content.
    void readEmptyElement();
    /// Reports the current element as unknown inside its parent and skips it.
    /// @p allowed names what may stand there, for the message.
    void unknownElement(QStringView allowed);
    /// Reports the current element as a repeat of one that may appear once.
    void repeatedElement();
    /// Reads every child element of the current one: @p read for each
    /// <@p name>, the others reported as unknown.
    template <class Read> void readChildren(QStringView name, Read read)
    {
        while (readNextChild()) {
            if (this->name() == name)
                read();
            else
                unknownElement(name);
        }
    }
    /// Reads what follows the root element; call when the root is done.
    void finish();

    /// Name of the current element.
    QStringView name() const { return mXml.name(); }
    /// Where the current element is, as a cheap token: positionOf() turns it
    /// into a line and column, which costs a walk over the text and is done
    /// only for what needs reporting (fastest in document order).
    using Location = qint64;
    Location location() const { return mElementEnd; }
    SourcePosition positionOf(Location location) { return mSource.tagStart(location); }
    /// The start tag of the current element.
    SourcePosition position() { return positionOf(mElementEnd); }
    /// "<plan>": the current element for messages.
    QString elementLabel() const;
    bool hasStopped() const { return mStopped; }

    /// Reports attributes other than @p allowed, and values longer than
    /// kMaxAttributeLength (those then count as absent for the readers below).
    void checkAttributes(std::initializer_list<QStringView> allowed);
    bool hasAttribute(QStringView name) const;
    /// The raw value, valid until the next element; nullopt when absent
    /// (reported if Required) or too long.
    std::optional<QStringView> attributeValue(QStringView name, Presence presence);
    /// The typed readers leave @p out alone when the attribute is absent (and
    /// Optional) or bad, and return whether it was present and good.
    bool readString(QStringView name, QString *out, Presence presence);
    /// A finite number (NaN and infinities are rejected) within
    /// [@p minimum, @p maximum].
    bool readNumber(QStringView name, double *out, Presence presence,
                    double minimum = -std::numeric_limits<double>::max(),
                    double maximum = std::numeric_limits<double>::max());
    static constexpr qint64 kAnyInteger = std::numeric_limits<qint64>::min();
    static constexpr qint64 kMaxInteger = std::numeric_limits<qint64>::max();
    /// A whole number within [@p minimum, @p maximum].
    bool readInteger(QStringView name, qint64 *out, Presence presence, qint64 minimum = kAnyInteger,
                     qint64 maximum = kMaxInteger);
    bool readInteger(QStringView name, int *out, Presence presence, qint64 minimum = kAnyInteger);
    bool readRegions(QStringView name, RegionSet *out, Presence presence);
    /// One or more game state names (gamestate.h), separated by white space
    /// or commas; @p single allows exactly one.
    bool readGameStates(QStringView name, GameStates *out, Presence presence, bool single = false);
    /// Checks the `format` attribute: absent is fine unless @p presence is
    /// Required; any value but @p format is reported.
    void checkFormat(int format, Presence presence);

    void error(SourcePosition where, const QString &message);
    void error(const QString &message) { error(position(), message); }
    /// A problem that does not make the document unreadable.
    void warning(SourcePosition where, const QString &message);
    int errorCount() const { return mErrorCount; }
    const QString &fileName() const { return mFileName; }
    Diagnostics takeDiagnostics() { return std::move(mDiagnostics); }

    /// Sorts diagnostics by position (stably) and caps them at
    /// kMaxDiagnostics plus one "too many errors" line.
    static void finalize(Diagnostics &diagnostics);

private:
    bool next();
    void enterElement();
    void leaveElement();
    void stop(SourcePosition where, const QString &message);
    void skipElement();
    QString attributeLabel(QStringView name) const;

    QString mFileName;
    XmlSource mSource;
    QXmlStreamReader mXml;
    qsizetype mFed = 0;
    std::vector<QStringView> mRejected; ///< attributes reported as too long
    std::vector<QString> mOpen;         ///< names of the open elements, reused buffers
    int mDepth = 0;                     ///< how many of mOpen are open
    QXmlStreamAttributes mAttributes;   ///< of the current element, released before the next token
    Location mElementEnd = 0;           ///< character offset after the current start tag
    qint64 mMarkupEnd = 0;              ///< character offset after the last tag or comment
    Diagnostics mDiagnostics;
    int mErrorCount = 0;
    bool mStopped = false;
};

/// Reads a document with @p parse, a callable that reads it through the
/// reader and returns it; gives it back only when there was no error. The
/// diagnostics are sorted and capped (XmlDocumentReader::finalize()).
template <class Document, class Parse>
std::pair<std::optional<Document>, Diagnostics>
readXmlDocument(const QByteArray &data, const QString &fileName, Parse parse)
{
    XmlDocumentReader reader(data, fileName);
    Document document = parse(reader);
    Diagnostics diagnostics = reader.takeDiagnostics();
    XmlDocumentReader::finalize(diagnostics);
    if (hasErrors(diagnostics))
        return {std::nullopt, std::move(diagnostics)};
    return {std::move(document), std::move(diagnostics)};
}

/// Reads the file at @p path with @p read (bytes, file name) -> Result, or
/// returns a Result whose diagnostics say why the file could not be read.
template <class Result, class Read> Result readXmlFile(const QString &path, Read read)
{
    Result result;
    if (const auto data = XmlDocumentReader::readFile(path, &result.diagnostics))
        return read(*data, path);
    return result;
}

} // namespace sc
