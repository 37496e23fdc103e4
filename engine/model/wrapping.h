// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

/// Marks a function whose unsigned arithmetic wraps around on purpose
/// (the random number generator, the UTF-8 scanner's eight-bytes-at-once
/// test): well-defined C++, but the sanitizer leg builds with clang's
/// -fsanitize=integer, which reports every wrap and every unsigned shift
/// that drops bits. Marking the few functions that mean it keeps the check
/// on everywhere else.
#if defined(__clang__)
#define SC_WRAPS_AROUND                                                                            \
    __attribute__((no_sanitize("unsigned-integer-overflow", "unsigned-shift-base")))
#else
#define SC_WRAPS_AROUND
#endif
