// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/io/xmlsource.h"

#include "engine/io/messagetext.h"
#include "engine/model/wrapping.h"

#include <QStringConverter>
#include <QStringDecoder>

#include <cstring>

namespace sc {

namespace {

bool isXmlSpace(char16_t c)
{
    return c == u' ' || c == u'\t' || c == u'\n' || c == u'\r';
}

QString hex(uint value, int width)
{
    return QStringLiteral("%1").arg(value, width, 16, QLatin1Char('0')).toUpper();
}

QString forbiddenCharacter(char32_t c)
{
    if (c == 0)
        return QStringLiteral("NUL character: this is binary data, not an XML document");
    return QStringLiteral("character U+%1 is not allowed in XML").arg(hex(uint(c), 4));
}

bool isForbidden(char32_t c)
{
    return (c < 0x20 && c != u'\t' && c != u'\n' && c != u'\r') || c == 0xFFFE || c == 0xFFFF;
}

struct Finding
{
    qsizetype index = -1;
    QString message;
};

/// Validates UTF-8 and refuses the characters XML forbids, in one pass. The
/// fast path takes eight ASCII bytes at a time that hold no control byte.
SC_WRAPS_AROUND Finding scanUtf8(QByteArrayView bytes)
{
    const auto *u = reinterpret_cast<const uchar *>(bytes.data());
    const qsizetype n = bytes.size();
    constexpr quint64 kHigh = 0x8080808080808080ULL;
    constexpr quint64 kSpaces = 0x2020202020202020ULL;
    qsizetype i = 0;
    while (i < n) {
        if (i + 8 <= n) {
            quint64 w;
            std::memcpy(&w, u + i, 8);
            // No byte >= 0x80 and none < 0x20 (the classic "has less than" trick).
            if ((w & kHigh) == 0 && ((w - kSpaces) & ~w & kHigh) == 0) {
                i += 8;
                continue;
            }
        }
        const uchar c = u[i];
        if (c < 0x80) {
            if (isForbidden(c))
                return {i, forbiddenCharacter(c)};
            ++i;
            continue;
        }
        int length = 0;
        char32_t cp = 0;
        char32_t minimum = 0;
        if (c >= 0xC2 && c <= 0xDF) {
            length = 2, cp = c & 0x1F, minimum = 0x80;
        } else if (c >= 0xE0 && c <= 0xEF) {
            length = 3, cp = c & 0x0F, minimum = 0x800;
        } else if (c >= 0xF0 && c <= 0xF4) {
            length = 4, cp = c & 0x07, minimum = 0x10000;
        }
        bool ok = length > 0 && i + length <= n;
        for (int k = 1; ok && k < length; ++k) {
            const uchar d = u[i + k];
            ok = (d & 0xC0) == 0x80;
            cp = (cp << 6) | (d & 0x3F);
        }
        ok = ok && cp >= minimum && cp <= 0x10FFFF && (cp < 0xD800 || cp > 0xDFFF);
        if (!ok) {
            return {i, QStringLiteral("invalid UTF-8 (byte 0x%1); the file must be UTF-8 or "
                                      "UTF-16 encoded")
                           .arg(hex(c, 2))};
        }
        if (isForbidden(cp))
            return {i, forbiddenCharacter(cp)};
        i += length;
    }
    return {};
}

Finding scanUtf16(QStringView text)
{
    const qsizetype n = text.size();
    for (qsizetype i = 0; i < n; ++i) {
        const char16_t c = text[i].unicode();
        if (QChar::isHighSurrogate(c) && i + 1 < n &&
            QChar::isLowSurrogate(text[i + 1].unicode())) {
            ++i;
            continue;
        }
        if (QChar::isSurrogate(c)) {
            return {i, QStringLiteral("invalid UTF-16 (unpaired surrogate U+%1)").arg(hex(c, 4))};
        }
        if (isForbidden(c))
            return {i, forbiddenCharacter(c)};
    }
    return {};
}

/// The value of the `encoding` pseudo-attribute of an XML declaration at the
/// start of @p bytes, and its index; empty if there is none.
std::pair<QByteArrayView, qsizetype> declaredEncoding(QByteArrayView bytes)
{
    constexpr qsizetype kMaxDeclaration = 1024;
    const qsizetype n = std::min(bytes.size(), kMaxDeclaration);
    if (n < 6 || std::memcmp(bytes.data(), "<?xml", 5) != 0 || !isXmlSpace(char16_t(bytes[5])))
        return {};
    qsizetype end = 5;
    while (end + 1 < n && !(bytes[end] == '?' && bytes[end + 1] == '>'))
        ++end;
    const QByteArrayView declaration = bytes.first(end);
    static constexpr char kKey[] = "encoding";
    qsizetype i = 0;
    while (i + qsizetype(sizeof kKey) - 1 <= declaration.size() &&
           std::memcmp(declaration.data() + i, kKey, sizeof kKey - 1) != 0)
        ++i;
    if (i + qsizetype(sizeof kKey) - 1 > declaration.size())
        return {};
    i += sizeof kKey - 1;
    const auto skipSpace = [&] {
        while (i < declaration.size() && isXmlSpace(char16_t(declaration[i])))
            ++i;
    };
    skipSpace();
    if (i >= declaration.size() || declaration[i] != '=')
        return {};
    ++i;
    skipSpace();
    if (i >= declaration.size() || (declaration[i] != '"' && declaration[i] != '\''))
        return {};
    const char quote = declaration[i++];
    qsizetype j = i;
    while (j < declaration.size() && declaration[j] != quote)
        ++j;
    return {declaration.sliced(i, j - i), i};
}

} // namespace

XmlSource::XmlSource(const QByteArray &data) : mData(data)
{
    checkBytes();
}

QString XmlSource::tooLargeMessage(qint64 bytes)
{
    return QStringLiteral("the file is %1 MiB (%2 bytes), more than the limit of %3 MiB")
        .arg(QString::number(double(bytes) / (1024 * 1024), 'f', 1), QString::number(bytes),
             QString::number(kMaxSize / (qsizetype(1024) * 1024)));
}

void XmlSource::checkBytes()
{
    const qsizetype n = mData.size();
    if (n > kMaxSize) {
        mProblem = tooLargeMessage(n);
        return;
    }
    if (n == 0) {
        mProblem = QStringLiteral("the file is empty");
        return;
    }
    std::optional<QStringConverter::Encoding> utf16;
    if (!readByteOrderMark(utf16))
        return;
    if (utf16 ? checkUtf16(*utf16) : checkUtf8())
        checkProlog();
}

bool XmlSource::readByteOrderMark(std::optional<QStringConverter::Encoding> &utf16)
{
    const qsizetype n = mData.size();
    const auto *b = reinterpret_cast<const uchar *>(mData.constData());
    if (n >= 3 && b[0] == 0xEF && b[1] == 0xBB && b[2] == 0xBF) {
        mStart = 3;
    } else if (n >= 4 && ((b[0] == 0 && b[1] == 0 && b[2] == 0xFE && b[3] == 0xFF) ||
                          (b[0] == 0xFF && b[1] == 0xFE && b[2] == 0 && b[3] == 0))) {
        mProblem = QStringLiteral("UTF-32 files are not supported; save the file as UTF-8");
        return false;
    } else if (n >= 2 && ((b[0] == 0xFE && b[1] == 0xFF) || (b[0] == 0xFF && b[1] == 0xFE))) {
        utf16 = b[0] == 0xFE ? QStringConverter::Utf16BE : QStringConverter::Utf16LE;
        mStart = 2;
    } else if (n >= 2 && b[0] == '<' && b[1] == 0) {
        utf16 = QStringConverter::Utf16LE; // no byte order mark, but "<" says which
    } else if (n >= 2 && b[0] == 0 && b[1] == '<') {
        utf16 = QStringConverter::Utf16BE;
    }
    return true;
}

bool XmlSource::checkUtf16(QStringConverter::Encoding encoding)
{
    mIsUtf8 = false;
    const QByteArrayView body = utf8();
    QStringDecoder decoder(encoding);
    mText = decoder.decode(body.first(body.size() & ~qsizetype(1)));
    if (body.size() % 2 != 0) {
        fail(mText.size(), QStringLiteral("the file ends in the middle of a UTF-16 character"));
        return false;
    }
    if (const Finding f = scanUtf16(mText); f.index >= 0) {
        fail(f.index, f.message);
        return false;
    }
    return true;
}

bool XmlSource::checkUtf8()
{
    const auto [encoding, at] = declaredEncoding(utf8());
    if (!encoding.isEmpty()) {
        const QByteArray name = encoding.toByteArray();
        const auto known = QStringConverter::encodingForName(name.constData());
        const QString shown = quoted(QString::fromLatin1(name));
        if (known && *known >= QStringConverter::Utf16 && *known <= QStringConverter::Utf32BE) {
            fail(mStart + at, QStringLiteral("the file declares encoding %1 but is not UTF-16 "
                                             "or UTF-32 encoded (it has no byte order mark)")
                                  .arg(shown));
            return false;
        }
        if (!known || *known != QStringConverter::Utf8) {
            fail(mStart + at,
                 QStringLiteral("unsupported encoding %1; save the file as UTF-8").arg(shown));
            return false;
        }
    }
    if (const Finding f = scanUtf8(utf8()); f.index >= 0) {
        fail(mStart + f.index, f.message);
        return false;
    }
    return true;
}

void XmlSource::checkProlog()
{
    // White space, the XML declaration, comments and processing
    // instructions may come before the root element; a DOCTYPE may not.
    const qsizetype end = size();
    const auto startsWith = [&](qsizetype at, QLatin1StringView what) {
        if (at + what.size() > end)
            return false;
        for (qsizetype k = 0; k < what.size(); ++k)
            if (unit(at + k) != what[k].unicode())
                return false;
        return true;
    };
    const auto skipPast = [&](qsizetype from, QLatin1StringView terminator) {
        for (qsizetype k = from; k < end; ++k)
            if (startsWith(k, terminator))
                return k + terminator.size();
        return end;
    };
    const qsizetype begin = mIsUtf8 ? mStart : 0;
    if (begin == end) { // a byte order mark and nothing else
        fail(begin, QStringLiteral("the file is empty"));
        return;
    }
    qsizetype i = begin;
    while (i < end && isXmlSpace(unit(i)))
        ++i;
    if (i == end) {
        fail(begin, QStringLiteral("the file is empty (it holds only white space)"));
        return;
    }
    for (;;) {
        while (i < end && isXmlSpace(unit(i)))
            ++i;
        if (startsWith(i, QLatin1StringView("<?")))
            i = skipPast(i + 2, QLatin1StringView("?>"));
        else if (startsWith(i, QLatin1StringView("<!--")))
            i = skipPast(i + 4, QLatin1StringView("-->"));
        else
            break;
    }
    if (startsWith(i, QLatin1StringView("<!DOCTYPE")))
        fail(i, QStringLiteral("document type declarations are not allowed"));
}

qsizetype XmlSource::size() const
{
    return mIsUtf8 ? mData.size() : mText.size();
}

char16_t XmlSource::unit(qsizetype index) const
{
    return mIsUtf8 ? char16_t(uchar(mData[index])) : mText[index].unicode();
}

void XmlSource::fail(qsizetype index, const QString &message)
{
    mProblem = message;
    mProblemPosition = positionOfIndex(index);
}

SourcePosition XmlSource::positionOfIndex(qsizetype index)
{
    Cursor c;
    c.index = mIsUtf8 ? mStart : 0;
    advanceToIndex(c, index);
    return toPosition(c);
}

void XmlSource::advanceToIndex(Cursor &c, qsizetype index) const
{
    index = std::min(index, size());
    if (mIsUtf8) {
        const auto *b = reinterpret_cast<const uchar *>(mData.constData());
        for (; c.index < index; ++c.index) {
            const uchar u = b[c.index];
            if ((u & 0xC0) != 0x80)
                c.offset += u >= 0xF0 ? 2 : 1;
            if (u == '\n')
                ++c.line, c.lineStart = c.offset;
        }
    } else {
        const QChar *t = mText.constData();
        for (; c.index < index; ++c.index) {
            ++c.offset;
            if (t[c.index] == u'\n')
                ++c.line, c.lineStart = c.offset;
        }
    }
}

void XmlSource::advanceToOffset(Cursor &c, qint64 offset) const
{
    const qsizetype n = size();
    if (mIsUtf8) {
        const auto *b = reinterpret_cast<const uchar *>(mData.constData());
        while (c.index < n && c.offset < offset) {
            const uchar u = b[c.index++];
            c.offset += u >= 0xF0 ? 2 : 1; // a lead byte; continuation bytes follow
            while (c.index < n && (b[c.index] & 0xC0) == 0x80)
                ++c.index;
            if (u == '\n')
                ++c.line, c.lineStart = c.offset;
        }
    } else {
        advanceToIndex(c, c.index + qsizetype(std::max<qint64>(0, offset - c.offset)));
    }
}

SourcePosition XmlSource::tagStart(qint64 end)
{
    // One walk from the previous tag to the end of this one, remembering
    // where the last '<' was: that is this tag's start.
    if (end < mCursor.offset)
        mCursor = Cursor{mIsUtf8 ? mStart : 0};
    Cursor c = mCursor;
    Cursor lt = mCursor;
    const qsizetype n = size();
    if (mIsUtf8) {
        const auto *b = reinterpret_cast<const uchar *>(mData.constData());
        while (c.index < n && c.offset < end) {
            const uchar u = b[c.index];
            if (u == '<')
                lt = c;
            ++c.index;
            if (u < 0x80) {
                ++c.offset;
                if (u == '\n')
                    ++c.line, c.lineStart = c.offset;
            } else {
                c.offset += u >= 0xF0 ? 2 : 1;
                while (c.index < n && (b[c.index] & 0xC0) == 0x80)
                    ++c.index;
            }
        }
    } else {
        const QChar *t = mText.constData();
        for (; c.index < n && c.offset < end; ++c.index, ++c.offset) {
            if (t[c.index] == u'<')
                lt = c;
            else if (t[c.index] == u'\n')
                ++c.line, c.lineStart = c.offset + 1;
        }
    }
    mCursor = lt;
    return toPosition(lt);
}

SourcePosition XmlSource::textStart(qint64 offset)
{
    if (offset < mCursor.offset)
        mCursor = Cursor{mIsUtf8 ? mStart : 0};
    advanceToOffset(mCursor, offset);
    qsizetype i = mCursor.index;
    while (i < size() && isXmlSpace(unit(i)))
        ++i;
    advanceToIndex(mCursor, i);
    return toPosition(mCursor);
}

} // namespace sc
