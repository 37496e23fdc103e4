// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/field.h"

namespace sc {

class XmlDocumentReader;
class XmlDocumentWriter;

/// Reads the current `<field length width [goal-width] [goal-depth]
/// [defense-depth] [defense-width] [center-radius]/>` element, which
/// planbases and situations share. Every size must be greater than 0.
Field readFieldElement(XmlDocumentReader &reader);
/// Writes `<field>` with length and width, and the other sizes where they
/// differ from the default field.
void writeFieldElement(XmlDocumentWriter &writer, const Field &field);

} // namespace sc
