// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/planbase.h"

#include <QByteArray>

namespace sc {

/// The planbase as canonical UTF-8 XML (docs/formats.md, "2. Planbase"): elements and
/// attributes in the order of docs/formats.md, two-space indentation, defaults
/// left out (clearance 200, radius 500, min 0, max unbounded, the default
/// field, each field size that is the default), regions in RegionSet's
/// canonical text, numbers without trailing zeros. The same model always
/// gives the same bytes, and readPlanbase() gives back an equal model (the
/// reader, too, says nullopt for a field that is the default).
QByteArray writePlanbase(const Planbase &planbase);

} // namespace sc
