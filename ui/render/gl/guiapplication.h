// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QGuiApplication>

#include <memory>

namespace sc {

/// Text on the field needs a QGuiApplication (QRawFont asks the platform
/// for a font engine), but `coach render` and the tests must run without a
/// display. Creates a QGuiApplication on the "offscreen" platform, whatever
/// DISPLAY and QT_QPA_PLATFORM say, unless a QGuiApplication exists
/// already (then returns null and changes nothing). Call it before any
/// QCoreApplication is made. The application gets a copy of @p argv;
/// read the arguments back with QCoreApplication::arguments().
std::unique_ptr<QGuiApplication> ensureGuiApplication(int argc, char **argv);

/// True if text can be drawn: a QGuiApplication exists.
bool hasGuiApplication();

} // namespace sc
