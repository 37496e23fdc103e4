// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/render/gl/glfunctions.h"

#include <QString>

#include <string>
#include <unordered_map>

namespace sc {

/// A linked GLSL program and its uniform locations, looked up once each.
class GlProgram
{
public:
    /// Compiles and links; @p defines (if any) go right after the fragment
    /// shader's #version line.
    bool build(GlFunctions &gl, const char *vertex, const char *fragment, QString *error,
               const char *defines = nullptr);
    void release(GlFunctions &gl);

    GLuint id() const { return mId; }
    GLint uniform(const char *name);

private:
    GlFunctions *mGl = nullptr;
    GLuint mId = 0;
    std::unordered_map<std::string, GLint> mUniforms;
};

} // namespace sc
