// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/render/gl/glfunctions.h"

namespace sc {

bool GlFunctions::load(const GlProcResolver &resolve, const char **missing)
{
// A type cannot stand in parentheses: reinterpret_cast<type>.
// NOLINTBEGIN(bugprone-macro-parentheses)
#define SC_GL_LOAD(type, name)                                                                     \
    name = reinterpret_cast<type>(resolve("gl" #name));                                            \
    if (!name) {                                                                                   \
        if (missing)                                                                               \
            *missing = "gl" #name;                                                                 \
        return false;                                                                              \
    }
    SC_GL_FUNCTIONS(SC_GL_LOAD)
#undef SC_GL_LOAD
    // NOLINTEND(bugprone-macro-parentheses)
    return true;
}

} // namespace sc
