// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/io/diagnostic.h"

#include <optional>

namespace sc {

/// What every reader of a document returns (planbase, situation, coach
/// memory, opponent profile): the document, or why there is none. With any
/// error `value` is empty (nothing is half loaded) and `diagnostics` says,
/// one line per problem, what is wrong where; warnings may come with a
/// document.
template <class T> struct ReadResult
{
    std::optional<T> value;
    Diagnostics diagnostics;
};

} // namespace sc
