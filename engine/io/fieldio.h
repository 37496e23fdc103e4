// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/field.h"

#include <optional>

namespace sc {

class XmlDocumentReader;
class XmlDocumentWriter;

/// Reads the current `<field length width [goal-width] [goal-depth]
/// [defense-depth] [defense-width] [center-radius]/>` element, which
/// planbases and situations share. Every size must be greater than 0.
/// The default field comes back as nullopt, as if it were not written:
/// the writers leave it out.
std::optional<Field> readFieldElement(XmlDocumentReader &reader);
/// Writes `<field>` with length and width, and the other sizes where they
/// differ from the default field; nothing for the default field itself.
void writeFieldElement(XmlDocumentWriter &writer, const std::optional<Field> &field);

} // namespace sc
