// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QMap>
#include <QString>

namespace sc {

/// Role name -> own robot id: who plays which part of a plan.
using Binding = QMap<QString, int>;

} // namespace sc
