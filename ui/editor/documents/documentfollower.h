// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QMetaObject>
#include <QObject>
#include <QPointer>

#include <utility>
#include <vector>

namespace sc {

/// The one document a view follows (usually the manager's current one) and
/// the connections the view made to it. follow() drops the connections to
/// the document before and lets the view connect to the new one, so that a
/// view never hears a document it no longer shows and none disconnects by
/// hand. Otherwise it reads as the QPointer it holds: it converts to the
/// document and clears itself when the document is deleted.
template <typename DocumentType> class DocumentFollower
{
public:
    DocumentFollower() = default;
    DocumentFollower(const DocumentFollower &) = delete;
    DocumentFollower &operator=(const DocumentFollower &) = delete;
    ~DocumentFollower() { dropConnections(); }

    DocumentType *document() const { return mDocument; }
    operator DocumentType *() const { return mDocument; }
    DocumentType *operator->() const { return mDocument; }

    /// Follows @p document (may be null). When it is not the one followed
    /// already, disconnects what was connected to that one and, for a
    /// document, keeps what @p connectTo(document) returns: a
    /// std::vector<QMetaObject::Connection> of the connections it made.
    /// Returns whether the followed document changed.
    template <typename ConnectTo> bool follow(DocumentType *document, ConnectTo &&connectTo)
    {
        if (document == mDocument)
            return false;
        dropConnections();
        mDocument = document;
        if (document)
            mConnections = std::forward<ConnectTo>(connectTo)(document);
        return true;
    }

private:
    void dropConnections()
    {
        for (const QMetaObject::Connection &connection : mConnections)
            QObject::disconnect(connection);
        mConnections.clear();
    }

    QPointer<DocumentType> mDocument;
    std::vector<QMetaObject::Connection> mConnections;
};

} // namespace sc
