// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>
#include <QString>
#include <QStringConverter>

#include <compare>
#include <optional>

namespace sc {

/// A 1-based line and column in a source file; columns count UTF-16 code
/// units, as QXmlStreamReader does.
struct SourcePosition
{
    qint64 line = 1;
    qint64 column = 1;
    auto operator<=>(const SourcePosition &) const = default;
};

/// The bytes of an XML document, checked before the parser sees them, and
/// the map from the parser's character offsets back to lines and columns.
///
/// The checks are the ones QXmlStreamReader does badly or not at all: size,
/// emptiness, encodings (UTF-8, or UTF-16 with a byte order mark; anything
/// else is refused by name), invalid UTF-8 and characters XML forbids (Qt
/// reports those without a useful position), and document type declarations,
/// which are refused before the parser could expand a single entity.
class XmlSource
{
public:
    static constexpr qint64 kMaxSize = qint64(32) * 1024 * 1024;

    explicit XmlSource(const QByteArray &data);

    /// Empty when the document can be handed to the parser; else what is wrong.
    const QString &problem() const { return mProblem; }
    SourcePosition problemPosition() const { return mProblemPosition; }

    /// UTF-8 documents are parsed from utf8() (without its byte order mark);
    /// UTF-16 ones were decoded to text().
    bool isUtf8() const { return mIsUtf8; }
    QByteArrayView utf8() const { return QByteArrayView(mData).sliced(mStart); }
    const QString &text() const { return mText; }

    /// Start of the tag that ends just before character offset @p end (the
    /// `<` searched backwards). Cheap when called for tags in document order.
    SourcePosition tagStart(qint64 end);
    /// Position of the first non-white-space character at or after @p offset.
    SourcePosition textStart(qint64 offset);

    /// "the file is 33.0 MiB (34603008 bytes), more than the limit of 32 MiB"
    static QString tooLargeMessage(qint64 bytes);

private:
    struct Cursor
    {
        qsizetype index = 0; ///< into the code units (bytes or UTF-16)
        qint64 offset = 0;   ///< in UTF-16 code units, QXmlStreamReader's characterOffset
        qint64 line = 1;
        qint64 lineStart = 0; ///< offset of the first character of the line
    };

    void checkBytes();
    /// The byte order mark (or a UTF-16 "<"): sets mStart and, for UTF-16,
    /// @p utf16; false with mProblem set for UTF-32.
    bool readByteOrderMark(std::optional<QStringConverter::Encoding> &utf16);
    bool checkUtf16(QStringConverter::Encoding encoding); ///< false: mProblem set
    bool checkUtf8();                                     ///< false: mProblem set
    void checkProlog();
    void fail(qsizetype index, const QString &message);
    SourcePosition positionOfIndex(qsizetype index);
    qsizetype size() const;
    char16_t unit(qsizetype index) const;
    void advanceToIndex(Cursor &c, qsizetype index) const;
    void advanceToOffset(Cursor &c, qint64 offset) const;
    static SourcePosition toPosition(const Cursor &c)
    {
        return {c.line, c.offset - c.lineStart + 1};
    }

    QByteArray mData;
    qsizetype mStart = 0;
    QString mText;
    bool mIsUtf8 = true;
    QString mProblem;
    SourcePosition mProblemPosition;
    Cursor mCursor;
};

} // namespace sc
